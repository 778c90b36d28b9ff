// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxPluginApi.h"

extern "C" int px_symbol_nobody_defines(int);

void parallaxRegisterPlugin_bad_missing_symbol(parallax::PluginRegistrar& registrar)
{
  if (px_symbol_nobody_defines(registrar.apiVersion()) != 0)
  {
    return;
  }
}
