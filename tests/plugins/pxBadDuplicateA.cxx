// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxPluginApi.h"

#include <vtkPassThrough.h>

void parallaxRegisterPlugin_bad_duplicate_a(parallax::PluginRegistrar& registrar)
{
  parallax::FilterEntry f;
  f.Name = "duplicate_filter";
  f.Label = "Duplicate A";
  f.Create = [](const parallax::FilterParameters&)
  { return vtkSmartPointer<vtkAlgorithm>(vtkSmartPointer<vtkPassThrough>::New()); };
  registrar.addFilter(f);
}
