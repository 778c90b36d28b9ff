// SPDX-License-Identifier: GPL-3.0-or-later
// `parallax probe INPUT --point x,y,z [--json]` and
// `parallax probe INPUT --line x0,y0,z0:x1,y1,z1 --samples N [--csv F] [--json]`.
#include "pxAtomicFile.h"
#include "pxCliCommand.h"
#include "pxError.h"
#include "pxProbe.h"
#include "pxReaderRegistry.h"
#include "pxReporter.h"

#include <vtkDataObject.h>
#include <vtkDataSet.h>

#include <CLI/CLI.hpp>

#include <array>
#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <string>

namespace
{
std::array<double, 3> parsePoint(const std::string& text, const std::string& option)
{
  std::array<double, 3> p{};
  std::istringstream in(text);
  char c1 = 0, c2 = 0, extra = 0;
  if (!(in >> p[0] >> c1 >> p[1] >> c2 >> p[2]) || c1 != ',' || c2 != ',' || (in >> extra) ||
      !std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
  {
    throw parallax::Error(option, "expected x,y,z (three numbers), got '" + text + "'");
  }
  return p;
}

class ProbeCommand : public parallax::CliCommand
{
public:
  CLI::App* setup(CLI::App& app) override
  {
    this->App = app.add_subcommand("probe",
      "Values of every array at a point or along a line (vtkProbeFilter: data at grid points, "
      "linear interpolation between)");
    this->App->add_option("input", this->Input, "Data file (volume, mesh, grid)")->required();
    auto* point = this->App->add_option("--point", this->Point, "Probe point x,y,z");
    auto* line = this->App->add_option(
      "--line", this->Line, "Line probe x0,y0,z0:x1,y1,z1 (both ends included)");
    point->excludes(line);
    this->App->add_option("--samples", this->Samples, "Line probe: number of samples (>= 2)")
      ->check(CLI::Range(2, 10000000))
      ->capture_default_str();
    this->App->add_option("--csv", this->Csv, "Line probe: write the samples as CSV to this file");
    this->App->add_flag("--json", this->Json, "Print JSON");
    return this->App;
  }

  int run(std::ostream& out, std::ostream&, parallax::Reporter& reporter) override
  {
    if (this->Point.empty() && this->Line.empty())
    {
      throw parallax::Error("probe", "give --point x,y,z or --line x0,y0,z0:x1,y1,z1");
    }
    if (!this->Point.empty() && (!this->Csv.empty() || this->App->count("--samples") > 0))
    {
      throw parallax::Error("probe", "--samples and --csv go with --line, not --point");
    }
    vtkSmartPointer<vtkDataObject> data =
      parallax::ReaderRegistry::instance().read(this->Input, &reporter);
    auto* dataset = vtkDataSet::SafeDownCast(data);
    if (!dataset)
    {
      throw parallax::Error(this->Input,
        std::string("is a ") + data->GetClassName() + ", not a dataset that can be probed");
    }
    parallax::ProbeResult result;
    if (!this->Point.empty())
    {
      result = parallax::ProbeResult::atPoint(dataset, parsePoint(this->Point, "--point"));
    }
    else
    {
      const auto colon = this->Line.find(':');
      if (colon == std::string::npos)
      {
        throw parallax::Error("--line", "expected x0,y0,z0:x1,y1,z1, got '" + this->Line + "'");
      }
      result = parallax::ProbeResult::alongLine(dataset,
        parsePoint(this->Line.substr(0, colon), "--line"),
        parsePoint(this->Line.substr(colon + 1), "--line"),
        this->Samples);
    }
    if (!this->Csv.empty())
    {
      parallax::writeTextAtomically(this->Csv, result.toCsv());
      reporter.info("wrote " + this->Csv);
    }
    if (this->Json)
    {
      out << result.toJson() << "\n";
    }
    else if (!this->Point.empty())
    {
      const auto& s = result.Samples.front();
      out << std::setprecision(10) << "Point: " << s.Position[0] << "," << s.Position[1] << ","
          << s.Position[2] << (s.Valid ? "" : " (outside the data)") << "\n";
      for (std::size_t c = 0; c < result.Columns.size() && s.Valid; ++c)
      {
        out << "  " << result.Columns[c].Name << ":";
        for (double v : s.Values[c])
        {
          out << " " << v;
        }
        out << "\n";
      }
    }
    else if (this->Csv.empty())
    {
      out << result.toCsv();
    }
    return 0;
  }

private:
  CLI::App* App = nullptr;
  std::string Input, Point, Line, Csv;
  int Samples = 100;
  bool Json = false;
};

const bool registered =
  parallax::registerCliCommand([] { return std::make_unique<ProbeCommand>(); });
} // namespace
