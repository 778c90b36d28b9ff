// SPDX-License-Identifier: GPL-3.0-or-later
// `parallax stats INPUT --array [point:|cell:]NAME[:COMPONENT] [--bins N] [--json]`: range,
// mean, standard deviation and histogram of one array.
#include "pxArrayStatistics.h"
#include "pxCliCommand.h"
#include "pxError.h"
#include "pxReaderRegistry.h"
#include "pxReporter.h"

#include <vtkDataObject.h>
#include <vtkDataSet.h>

#include <CLI/CLI.hpp>

#include <ostream>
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
    out << (this->Json ? stats.toJson() + "\n" : stats.toText());
    return 0;
  }

private:
  CLI::App* App = nullptr;
  std::string Input, Array;
  int Bins = 16;
  bool Json = false;
};

const bool registered =
  parallax::registerCliCommand([] { return std::make_unique<StatsCommand>(); });
} // namespace
