// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxPluginApi.h"

#include <stdexcept>

void parallaxRegisterPlugin_bad_throws(parallax::PluginRegistrar& registrar)
{
  parallax::FilterEntry f;
  f.Name = "never_registered";
  f.Label = "Never";
  f.Create = [](const parallax::FilterParameters&) { return vtkSmartPointer<vtkAlgorithm>(); };
  registrar.addFilter(f); // staged, then dropped with the whole plugin
  throw std::runtime_error("deliberate failure while registering");
}
