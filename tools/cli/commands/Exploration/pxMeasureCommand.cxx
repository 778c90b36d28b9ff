// SPDX-License-Identifier: GPL-3.0-or-later
// `parallax measure [INPUT] --distance P1 P2 --angle A B C [--json]`: distance and angle
// measurement; a point is x,y,z (world coordinates) or id:N (point N of INPUT).
// Its setup also adds `--range-over-time` to `parallax render` (see pxExplorationCli.h).
#include "pxCliCommand.h"
#include "pxError.h"
#include "pxExplorationCli.h"
#include "pxMeasure.h"
#include "pxReaderRegistry.h"
#include "pxReporter.h"

#include <vtkDataObject.h>
#include <vtkDataSet.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <iomanip>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
class MeasureCommand : public parallax::CliCommand
{
public:
  CLI::App* setup(CLI::App& app) override
  {
    // The render subcommand is the core CLI's; the exploration render extension reads this.
    for (CLI::App* render :
      app.get_subcommands([](CLI::App* sub) { return sub->get_name() == "render"; }))
    {
      CLI::Option* overTime = render->add_flag("--range-over-time",
        parallax::renderRangeOverTime(),
        "With --color-by: the colour range over every time step of a time-varying file "
        "(.pvd collection)");
      for (const char* other : { "--color-by", "--range" })
      {
        try
        {
          CLI::Option* option = render->get_option(other);
          if (other[2] == 'c')
          {
            overTime->needs(option);
          }
          else
          {
            overTime->excludes(option);
          }
        }
        catch (const CLI::OptionNotFound&)
        {
        }
      }
    }
    this->App = app.add_subcommand("measure",
      "Distance between two points and the angle at a vertex; a point is x,y,z or id:N (point "
      "N of INPUT)");
    this->App->add_option("input", this->Input, "Data file (needed for point ids)");
    this->App->add_option("--distance", this->Distance, "Two points P1 P2")->expected(2);
    this->App->add_option("--angle", this->Angle, "Three points A B C: the angle at B")
      ->expected(3);
    this->App->add_flag("--json", this->Json, "Print JSON");
    return this->App;
  }

  int run(std::ostream& out, std::ostream&, parallax::Reporter& reporter) override
  {
    if (this->Distance.empty() && this->Angle.empty())
    {
      throw parallax::Error("measure", "give --distance P1 P2 and/or --angle A B C");
    }
    vtkSmartPointer<vtkDataObject> data;
    vtkDataSet* dataset = nullptr;
    if (!this->Input.empty())
    {
      data = parallax::ReaderRegistry::instance().read(this->Input, &reporter);
      dataset = vtkDataSet::SafeDownCast(data);
      if (!dataset)
      {
        throw parallax::Error(
          this->Input, std::string("is a ") + data->GetClassName() + ", not a dataset with points");
      }
    }
    using parallax::Measure;
    nlohmann::json j = nlohmann::json::object();
    std::ostringstream text;
    text << std::setprecision(10);
    auto print = [&text](const Measure::Point& p)
    { text << "(" << p[0] << ", " << p[1] << ", " << p[2] << ")"; };
    if (!this->Distance.empty())
    {
      const Measure::Point a = Measure::point(dataset, this->Distance[0], "--distance");
      const Measure::Point b = Measure::point(dataset, this->Distance[1], "--distance");
      const double d = Measure::distance(a, b);
      j["distance"] = { { "value", d }, { "points", { a, b } } };
      text << "Distance: " << d << " from ";
      print(a);
      text << " to ";
      print(b);
      text << "\n";
    }
    if (!this->Angle.empty())
    {
      const Measure::Point a = Measure::point(dataset, this->Angle[0], "--angle");
      const Measure::Point b = Measure::point(dataset, this->Angle[1], "--angle");
      const Measure::Point c = Measure::point(dataset, this->Angle[2], "--angle");
      const double deg = Measure::angleDegrees(a, b, c);
      j["angle"] = { { "degrees", deg }, { "points", { a, b, c } } };
      text << "Angle: " << deg << " degrees at ";
      print(b);
      text << " between ";
      print(a);
      text << " and ";
      print(c);
      text << "\n";
    }
    out << (this->Json ? j.dump(2) + "\n" : text.str());
    return 0;
  }

private:
  CLI::App* App = nullptr;
  std::string Input;
  std::vector<std::string> Distance, Angle;
  bool Json = false;
};

const bool registered =
  parallax::registerCliCommand([] { return std::make_unique<MeasureCommand>(); });
} // namespace
