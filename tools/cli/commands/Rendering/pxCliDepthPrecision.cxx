// SPDX-License-Identifier: GPL-3.0-or-later
// `parallax depth-precision`: z-fighting thresholds measured in own framebuffers (16, 24, 32,
// 32f bits) against the analytic depth resolution, for several near planes.
#include "pxCliCommand.h"
#include "pxDepthPrecision.h"
#include "pxError.h"
#include "pxLineChart.h"
#include "pxOffscreenWindow.h"
#include "pxReporter.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <vtkGenericOpenGLRenderWindow.h>

#include <cmath>
#include <iomanip>
#include <ostream>

namespace parallax
{
namespace
{
class DepthPrecisionCommand : public CliCommand
{
public:
  CLI::App* setup(CLI::App& app) override
  {
    CLI::App* sub = app.add_subcommand("depth-precision",
      "Measure z-fighting thresholds in own 16/24/32/32f-bit depth buffers against the "
      "analytic resolution z^2 (f-n) / (f n 2^b)");
    sub->add_option("--format", this->Formats, "Depth formats: 16, 24, 32, 32f")
      ->capture_default_str();
    sub->add_option("--near", this->Nears, "Near planes (m)")->capture_default_str();
    sub->add_option("--far", this->Far, "Far plane (m)")->capture_default_str();
    sub->add_option("--distance", this->Distance, "Distance of the surfaces (m)")
      ->capture_default_str();
    sub->add_flag("--reset-clipping",
      this->Reset,
      "Let VTK reset the clipping range as its interactors do (shows why a near plane seemed "
      "not to matter)");
    sub->add_option("--plot", this->Plot, "PNG chart of the analytic resolution over distance");
    sub->add_flag("--json", this->Json, "Print JSON");
    return sub;
  }

  int run(std::ostream& out, std::ostream&, Reporter& reporter) override
  {
    if (!(this->Far > 0.0) || !(this->Distance > 0.0))
    {
      throw Error("depth-precision", "--far and --distance must be positive");
    }
    std::vector<DepthFormat> formats;
    for (const auto& f : this->Formats)
    {
      DepthFormat format;
      if (!parseDepthFormat(f, format))
      {
        throw Error("--format " + f, "expected 16, 24, 32 or 32f");
      }
      formats.push_back(format);
    }
    for (double n : this->Nears)
    {
      if (!(n > 0.0) || !(n < this->Distance) || !(this->Distance < this->Far))
      {
        throw Error("--near", "need 0 < near < distance < far");
      }
    }
    OffscreenWindow window(256, 256);
    nlohmann::json rows = nlohmann::json::array();
    if (!this->Json)
    {
      out << "format  near      far       distance  analytic-dz   measured-dz   ratio"
          << (this->Reset ? "   (clipping range reset by VTK)" : "") << "\n";
    }
    for (DepthFormat format : formats)
    {
      for (double n : this->Nears)
      {
        DepthPrecisionExperiment e(window.window());
        e.Format = format;
        e.Near = n;
        e.Far = this->Far;
        e.Distance = this->Distance;
        e.ResetClippingRange = this->Reset;
        const double analytic = depthResolution(format, n, this->Far, this->Distance);
        const double measured = e.threshold();
        rows.push_back({ { "format", depthFormatName(format) },
          { "near", n },
          { "far", this->Far },
          { "distance", this->Distance },
          { "analytic", analytic },
          { "measured", measured },
          { "ratio", measured / analytic } });
        if (!this->Json)
        {
          out << std::left << std::setw(8) << depthFormatName(format) << std::setw(10) << n
              << std::setw(10) << this->Far << std::setw(10) << this->Distance << std::scientific
              << std::setprecision(3) << std::setw(14) << analytic << std::setw(14) << measured
              << std::fixed << std::setprecision(2) << measured / analytic << std::defaultfloat
              << std::setprecision(6) << "\n";
        }
      }
    }
    if (this->Json)
    {
      out << nlohmann::json{ { "reset_clipping", this->Reset }, { "samples", rows } }.dump(2)
          << "\n";
    }
    if (!this->Plot.empty())
    {
      LineChart chart;
      chart.Title = "Depth resolution over distance (far " + std::to_string(this->Far) + " m)";
      chart.XLabel = "distance z (m)";
      chart.YLabel = "log10 resolvable dz (m)";
      const double n0 = this->Nears.front();
      for (int i = 0; i <= 100; ++i)
      {
        chart.X.push_back(n0 + (this->Far - n0) * std::pow(i / 100.0, 2.0));
      }
      for (DepthFormat format : formats)
      {
        for (double n : this->Nears)
        {
          LineChart::Series s;
          s.Name = std::string(depthFormatName(format)) + " bit, near " + std::to_string(n);
          for (double z : chart.X)
          {
            s.Y.push_back(std::log10(depthResolution(format, n, this->Far, std::max(z, n))));
          }
          chart.Lines.push_back(std::move(s));
        }
      }
      chart.writePng(this->Plot);
      reporter.info("wrote " + this->Plot);
    }
    return 0;
  }

private:
  std::vector<std::string> Formats{ "16", "24", "32f" };
  std::vector<double> Nears{ 0.01, 0.1, 1.0 };
  double Far = 100.0;
  double Distance = 2.0;
  bool Reset = false;
  bool Json = false;
  std::string Plot;
};

const bool registered =
  registerCliCommand([] { return std::make_unique<DepthPrecisionCommand>(); });
} // namespace
} // namespace parallax
