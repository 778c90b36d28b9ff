// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxPluginApi.h"

extern "C" int px_hidden_dependency_answer();

void parallaxRegisterPlugin_bad_missing_library(parallax::PluginRegistrar& registrar)
{
  if (px_hidden_dependency_answer() != registrar.apiVersion())
  {
    return;
  }
}
