// SPDX-License-Identifier: GPL-3.0-or-later
// `parallax stats INPUT --array [point:|cell:]NAME[:COMPONENT] [--bins N] [--json]`: range,
// mean, standard deviation and histogram of one array; with --over-time also the array's
// range at every time step of a time-varying file (a .pvd collection) and over all of them.
#include "pxArrayStatistics.h"
#include "pxCliCommand.h"
#include "pxColorMapping.h"
#include "pxError.h"
#include "pxReaderRegistry.h"
#include "pxReporter.h"
#include "pxTimeRange.h"

#include <vtkDataObject.h>
#include <vtkDataSet.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <iomanip>
#include <ostream>
#include <sstream>
#include <string>

namespace
{
class StatsCommand : public parallax::CliCommand
{
public:
  CLI::App* setup(CLI::App& app) override
  {
    this->App = app.add_subcommand(
      "stats", "Statistics of one array: count, range, mean, standard deviation, histogram");
    this->App->add_option("input", this->Input, "Data file")->required();
    this->App->add_option("--array", this->Array, "[point:|cell:]NAME[:COMPONENT|magnitude]")
      ->required();
    this->App->add_option("--bins", this->Bins, "Histogram bins")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
    this->App->add_flag("--over-time",
      this->OverTime,
      "Also the range at every time step (a time-varying file such as .pvd) and over all");
    this->App->add_flag("--json", this->Json, "Print JSON");
    return this->App;
  }

  int run(std::ostream& out, std::ostream&, parallax::Reporter& reporter) override
  {
    vtkSmartPointer<vtkDataObject> data =
      parallax::ReaderRegistry::instance().read(this->Input, &reporter);
    auto* dataset = vtkDataSet::SafeDownCast(data);
    if (!dataset)
    {
      throw parallax::Error(
        this->Input, std::string("is a ") + data->GetClassName() + ", not a dataset with arrays");
    }
    const auto stats = parallax::ArrayStatistics::compute(dataset, this->Array, this->Bins);
    if (!this->OverTime)
    {
      out << (this->Json ? stats.toJson() + "\n" : stats.toText());
      return 0;
    }
    const parallax::TimeRange overTime =
      parallax::TimeRange::ofFile(this->Input, parallax::ColorBy::parse(this->Array));
    if (this->Json)
    {
      nlohmann::json j = nlohmann::json::parse(stats.toJson());
      nlohmann::json steps = nlohmann::json::array();
      for (std::size_t i = 0; i < overTime.PerStep.size(); ++i)
      {
        nlohmann::json step = { { "range", { overTime.PerStep[i][0], overTime.PerStep[i][1] } } };
        if (i < overTime.Times.size())
        {
          step["time"] = overTime.Times[i];
        }
        steps.push_back(step);
      }
      j["over_time"] = { { "range", { overTime.Range[0], overTime.Range[1] } },
        { "steps", steps } };
      out << j.dump(2) << "\n";
      return 0;
    }
    out << stats.toText();
    std::ostringstream text;
    text << std::setprecision(6);
    text << "Over time (" << overTime.PerStep.size()
         << (overTime.Times.empty() ? " step, the file has no time steps" : " time steps")
         << "): range " << overTime.Range[0] << " .. " << overTime.Range[1] << "\n";
    for (std::size_t i = 0; i < overTime.PerStep.size() && !overTime.Times.empty(); ++i)
    {
      text << "  t = " << overTime.Times[i] << ": " << overTime.PerStep[i][0] << " .. "
           << overTime.PerStep[i][1] << "\n";
    }
    out << text.str();
    return 0;
  }

private:
  CLI::App* App = nullptr;
  std::string Input, Array;
  int Bins = 16;
  bool Json = false;
  bool OverTime = false;
};

const bool registered =
  parallax::registerCliCommand([] { return std::make_unique<StatsCommand>(); });
} // namespace
