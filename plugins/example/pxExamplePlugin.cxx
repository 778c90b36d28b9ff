// SPDX-License-Identifier: GPL-3.0-or-later
// The example plugin's registration: everything it adds goes through the registrar.
#include "pxExampleCircleTracker.h"
#include "pxExamplePanel.h"
#include "vtkExamplePointListReader.h"
#include "vtkExamplePosterizePass.h"
#include "vtkExampleWaveFilter.h"

#include "pxFilterRegistry.h"
#include "pxPluginApi.h"
#include "pxReaderRegistry.h"
#include "pxRenderPassRegistry.h"
#ifdef EXAMPLE_WITH_SOUND
#include "pxSoundSourceRegistry.h"
#endif
#include "pxTrackerDriverRegistry.h"

#include <vtkSmartPointer.h>

#include <cmath>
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

  // A post-processing render pass with its own shader: `parallax render --pass
  // example_posterize`, View > Render pass.
  parallax::RenderPassEntry posterize;
  posterize.Name = "example_posterize";
  posterize.Label = "Posterise, 4 levels (example plugin)";
  posterize.Help = "Every colour channel rounded to 0, 1/3, 2/3 or 1 (a toon look)";
  posterize.Create = [](const parallax::RenderPassContext& context)
  {
    auto pass = vtkSmartPointer<vtkExamplePosterizePass>::New();
    pass->SetDelegatePass(context.Delegate);
    pass->SetLevels(4);
    return vtkSmartPointer<vtkRenderPass>(pass);
  };
  registrar.addRenderPass(posterize);

  // A head-tracker driver: `parallax tracker echo example_circle:?radius=0.5`, Display panel.
  parallax::TrackerDriverEntry circle;
  circle.Name = "example_circle";
  circle.Label = "Circling head (example plugin)";
  circle.Help = "example_circle:[?radius=M&period=S&rate=HZ&count=N]: a simulated head on a "
                "horizontal circle about (0, 1.6, 0.6) m";
  circle.Create = [] { return std::unique_ptr<parallax::TrackerDriver>(new ExampleCircleTracker); };
  registrar.addTrackerDriver(circle);

#ifdef EXAMPLE_WITH_SOUND
  // A sound source: "signal": {"type": "example_chirp", "start": 200, "end": 2000, ...} in a
  // scene's "sounds" section (`parallax auralize`).
  parallax::SoundSourceEntry chirp;
  chirp.Name = "example_chirp";
  chirp.Label = "Linear chirp (example plugin)";
  chirp.Help = "A sine sweeping linearly from start to end Hz in length seconds, looped";
  chirp.Parameters = { { "start", 200, 1, 20000, "Hz at the beginning" },
    { "end", 2000, 1, 20000, "Hz at the end" },
    { "length", 1, 0.01, 60, "seconds per sweep" },
    { "level_db", -20, -120, 0, "RMS level in dBFS" } };
  chirp.Generate = [](const parallax::SoundSourceRequest& q)
  {
    const double f0 = q.number("start"), f1 = q.number("end"), T = q.number("length");
    const double peak = std::sqrt(2.0) * std::pow(10.0, q.number("level_db") / 20.0);
    const auto n = static_cast<std::size_t>(std::lround(T * q.SampleRate));
    std::vector<float> s(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      const double t = static_cast<double>(i) / q.SampleRate;
      // Phase of a linear sweep: 2 pi (f0 t + (f1 - f0) t^2 / (2 T)).
      const double phase = 2.0 * 3.14159265358979323846 * (f0 * t + (f1 - f0) * t * t / (2.0 * T));
      s[i] = static_cast<float>(peak * std::sin(phase));
    }
    return s;
  };
  registrar.addSoundSource(chirp);
#endif

  registrar.addPanel({ "example_panel",
    "Example",
    [](const parallax::PanelContext& context) -> QWidget* { return new ExamplePanel(context); } });
}
