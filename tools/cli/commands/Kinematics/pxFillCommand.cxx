// SPDX-License-Identifier: GPL-3.0-or-later
// `parallax fill`: gap filling of a marker trial (rigid-body fill from segment fits, then
// cubic splines up to a maximum gap), written as marker CSV, TRC or C3D.
#include "pxC3DFile.h"
#include "pxCliCommand.h"
#include "pxError.h"
#include "pxGapFilling.h"
#include "pxMarkerCsv.h"
#include "pxMarkerTrial.h"
#include "pxReporter.h"
#include "pxSegmentDefinition.h"
#include "pxSegmentFitter.h"
#include "pxTrcFile.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace
{
using nlohmann::json;

std::string lowerExtension(const std::string& path)
{
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return {};
  }
  std::string ext = path.substr(dot);
  std::transform(ext.begin(),
    ext.end(),
    ext.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

class FillCommand : public parallax::CliCommand
{
public:
  CLI::App* setup(CLI::App& app) override
  {
    CLI::App* cmd = app.add_subcommand("fill",
      "Fill marker gaps: rigid-body fill from segment fits, then cubic splines up to a maximum "
      "gap");
    cmd->add_option("trial", this->Input, "Trial to fill (C3D, TRC or marker CSV)")->required();
    cmd
      ->add_option("-o,--output",
        this->Output,
        "Filled trial; the format by extension: .csv (marker CSV), .trc or .c3d")
      ->required();
    cmd->add_option("--static",
      this->Static,
      "Static trial for the segment models of the rigid-body fill (with --segments)");
    cmd->add_option("--segments", this->Segments, "Segment definitions (JSON) for the rigid fill");
    cmd->add_option("--max-gap",
      this->MaxGap,
      "Fill remaining gaps of at most this many frames by natural cubic splines (0: none)");
    cmd->add_flag("--json", this->Json, "Print a JSON summary on stdout");
    return cmd;
  }

  int run(std::ostream& out, std::ostream&, parallax::Reporter& reporter) override
  {
    using namespace parallax;
    const std::string ext = lowerExtension(this->Output);
    if (ext != ".csv" && ext != ".trc" && ext != ".c3d")
    {
      throw Error(this->Output, "unsupported output type '" + ext + "' (use .csv, .trc or .c3d)");
    }
    if (this->Static.empty() != this->Segments.empty())
    {
      throw Error("--static", "the rigid-body fill needs both --static and --segments");
    }
    if (this->Static.empty() && this->MaxGap <= 0)
    {
      throw Error("fill", "nothing to do: give --static and --segments, or --max-gap N");
    }
    std::vector<std::string> warnings;
    MarkerTrial trial = readMarkerTrial(this->Input, &warnings);
    json segments = json::array();
    std::size_t rigid = 0;
    if (!this->Static.empty())
    {
      const SegmentSet set = SegmentSet::read(this->Segments);
      const MarkerTrial still = readMarkerTrial(this->Static, &warnings);
      for (const SegmentDefinition& def : set.Segments)
      {
        const SegmentModel model = SegmentModel::fromStatic(still, def, {}, this->Static);
        const std::size_t n = fillGapsRigid(trial, model, {}, this->Input);
        rigid += n;
        segments.push_back({ { "name", def.Name }, { "filled", n } });
      }
    }
    for (const std::string& w : warnings)
    {
      reporter.warning(w);
    }
    const std::size_t spline =
      this->MaxGap > 0
        ? fillGapsSpline(trial, static_cast<std::size_t>(this->MaxGap), {}, this->Input)
        : 0;
    std::size_t missing = 0;
    for (std::size_t f = 0; f < trial.Frames; ++f)
    {
      for (std::size_t m = 0; m < trial.markerCount(); ++m)
      {
        missing += trial.valid(f, m) ? 0 : 1;
      }
    }
    if (ext == ".csv")
    {
      writeMarkerCsv(this->Output, trial);
    }
    else if (ext == ".trc")
    {
      writeTrc(this->Output, trial);
    }
    else
    {
      writeC3D(this->Output, makeC3DFile(trial));
    }
    if (this->Json)
    {
      json markers = json::object();
      if (!trial.Filled.empty())
      {
        for (std::size_t m = 0; m < trial.markerCount(); ++m)
        {
          std::size_t n = 0;
          for (std::size_t f = 0; f < trial.Frames; ++f)
          {
            n += trial.Filled[f * trial.markerCount() + m];
          }
          if (n > 0)
          {
            markers[trial.Labels[m]] = n;
          }
        }
      }
      json summary = { { "input", this->Input },
        { "output", this->Output },
        { "rigid_filled", rigid },
        { "spline_filled", spline },
        { "still_missing", missing },
        { "segments", segments },
        { "filled_per_marker", markers } };
      out << summary.dump(2) << "\n";
    }
    return 0;
  }

private:
  std::string Input;
  std::string Output;
  std::string Static;
  std::string Segments;
  int MaxGap = 0;
  bool Json = false;
};

const bool registered =
  parallax::registerCliCommand([] { return std::make_unique<FillCommand>(); });
} // namespace
