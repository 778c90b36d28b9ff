// SPDX-License-Identifier: GPL-3.0-or-later
// The example plugin's registration: everything it adds goes through the registrar.
#include "pxExamplePanel.h"
#include "vtkExamplePointListReader.h"
#include "vtkExampleWaveFilter.h"

#include "pxFilterRegistry.h"
#include "pxPluginApi.h"
#include "pxReaderRegistry.h"

#include <vtkSmartPointer.h>

#include <limits>

void parallaxRegisterPlugin_example(parallax::PluginRegistrar& registrar)
{
  parallax::ReaderEntry reader;
  reader.Name = "Point list (example plugin)";
  reader.Extensions = { ".pxpts" };
  reader.Create = [](const std::string& path)
  {
    auto r = vtkSmartPointer<vtkExamplePointListReader>::New();
    r->SetFileName(path.c_str());
    return vtkSmartPointer<vtkAlgorithm>(r);
  };
  registrar.addReader(reader);

  // Declared properties: the scene file, `parallax apply --set` and the GUI's generated
  // editor all come from this declaration.
  parallax::FilterEntry wave;
  wave.Name = "example_wave";
  wave.Label = "Wave (example plugin)";
  wave.Help = "Move points along z by amplitude * sin(2 pi x / wavelength)";
  parallax::FilterProperty amplitude;
  amplitude.Name = "amplitude";
  amplitude.Label = "Amplitude";
  amplitude.Kind = parallax::FilterProperty::Type::Number;
  amplitude.Default = { 0.1 };
  amplitude.Help = "Largest displacement";
  parallax::FilterProperty wavelength;
  wavelength.Name = "wavelength";
  wavelength.Label = "Wavelength";
  wavelength.Kind = parallax::FilterProperty::Type::Number;
  wavelength.Default = { 1.0 };
  wavelength.Minimum = std::numeric_limits<double>::min();
  wavelength.Help = "Length of one wave along x (> 0)";
  wave.Properties = { amplitude, wavelength };
  wave.Create = [](const parallax::FilterParameters& p)
  {
    auto f = vtkSmartPointer<vtkExampleWaveFilter>::New();
    f->SetAmplitude(p.number("amplitude"));
    f->SetWavelength(p.number("wavelength"));
    return vtkSmartPointer<vtkAlgorithm>(f);
  };
  registrar.addFilter(wave);

  registrar.addPanel({ "example_panel",
    "Example",
    [](const parallax::PanelContext& context) -> QWidget* { return new ExamplePanel(context); } });
}
