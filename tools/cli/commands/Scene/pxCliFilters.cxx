// SPDX-License-Identifier: GPL-3.0-or-later
// `parallax filters` and `parallax apply`: the filter registry on the command line.
#include "pxCliCommand.h"
#include "pxDataWriter.h"
#include "pxDatasetInfo.h"
#include "pxError.h"
#include "pxFilterRegistry.h"
#include "pxReaderRegistry.h"
#include "pxReporter.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <vtkDataObject.h>

#include <cmath>
#include <filesystem>
#include <ostream>

namespace parallax
{
namespace
{
nlohmann::json propertyJson(const FilterProperty& p)
{
  nlohmann::json j = { { "name", p.Name },
    { "label", p.Label },
    { "type", filterPropertyTypeName(p.Kind) },
    { "help", p.Help } };
  if (p.Kind == FilterProperty::Type::Text || p.Kind == FilterProperty::Type::Choice)
  {
    j["default"] = p.DefaultText;
  }
  else if (p.Kind == FilterProperty::Type::Vector3)
  {
    j["default"] = p.Default;
  }
  else if (p.Kind == FilterProperty::Type::Boolean)
  {
    j["default"] = !p.Default.empty() && p.Default[0] != 0.0;
  }
  else
  {
    j["default"] = p.Default.empty() ? 0.0 : p.Default[0];
    if (std::isfinite(p.Minimum) && p.Minimum > -1e299)
    {
      j["minimum"] = p.Minimum;
    }
    if (std::isfinite(p.Maximum) && p.Maximum < 1e299)
    {
      j["maximum"] = p.Maximum;
    }
  }
  if (!p.Choices.empty())
  {
    j["choices"] = p.Choices;
  }
  return j;
}

class FiltersCommand : public CliCommand
{
public:
  CLI::App* setup(CLI::App& app) override
  {
    CLI::App* sub = app.add_subcommand(
      "filters", "List the filters (for 'apply' and scene files) with their properties");
    sub->add_flag("--json", this->Json, "Print JSON");
    return sub;
  }

  int run(std::ostream& out, std::ostream&, Reporter&) override
  {
    const auto& entries = FilterRegistry::instance().entries();
    if (this->Json)
    {
      nlohmann::json list = nlohmann::json::array();
      for (const auto& e : entries)
      {
        nlohmann::json properties = nlohmann::json::array();
        for (const auto& p : e.Properties)
        {
          properties.push_back(propertyJson(p));
        }
        list.push_back({ { "name", e.Name },
          { "label", e.Label },
          { "help", e.Help },
          { "provider", e.Provider },
          { "properties", properties } });
      }
      out << list.dump(2) << "\n";
      return 0;
    }
    for (const auto& e : entries)
    {
      out << e.Name << "  (" << e.Label << ")  " << e.Help << "\n";
      for (const auto& p : e.Properties)
      {
        out << "    " << p.Name << " [" << filterPropertyTypeName(p.Kind) << ", default "
            << propertyJson(p)["default"].dump() << "]  " << p.Help << "\n";
      }
    }
    return 0;
  }

private:
  bool Json = false;
};

class ApplyCommand : public CliCommand
{
public:
  CLI::App* setup(CLI::App& app) override
  {
    CLI::App* sub = app.add_subcommand("apply", "Run a filter on a data file and write the result");
    sub->add_option("input", this->Input, "Data file")->required();
    sub->add_option("-f,--filter", this->Filter, "Filter name (see 'parallax filters')")
      ->required();
    sub->add_option("--set", this->Assignments, "Property NAME=VALUE (vectors as x,y,z)");
    sub->add_option("-o,--output", this->Output, "Output file (.vtp .vtu .vti .vtk .stl .ply .obj)")
      ->required();
    sub->add_flag("--json", this->Json, "Print facts about the result as JSON");
    return sub;
  }

  int run(std::ostream& out, std::ostream&, Reporter& reporter) override
  {
    const FilterRegistry& filters = FilterRegistry::instance();
    if (!filters.find(this->Filter))
    {
      throw Error("--filter " + this->Filter, filters.validate(this->Filter, {}));
    }
    FilterParameters parameters;
    for (const auto& a : this->Assignments)
    {
      filters.parseAssignment(this->Filter, a, parameters);
    }
    const std::string problem = filters.validate(this->Filter, parameters);
    if (!problem.empty())
    {
      throw Error("--set", problem);
    }
    vtkSmartPointer<vtkDataObject> input = ReaderRegistry::instance().read(this->Input, &reporter);
    vtkSmartPointer<vtkDataObject> result =
      filters.apply(this->Filter, parameters, input, &reporter);
    DataWriter::write(result, this->Output);
    DatasetInfo facts = DatasetInfo::describe(result);
    facts.File = this->Output;
    facts.Format = this->Filter + " output";
    std::error_code ec;
    facts.FileSize = static_cast<long long>(std::filesystem::file_size(this->Output, ec));
    if (this->Json)
    {
      out << facts.toJson() << "\n";
    }
    else
    {
      out << facts.toText();
    }
    reporter.info("wrote " + this->Output);
    return 0;
  }

private:
  std::string Input;
  std::string Filter;
  std::vector<std::string> Assignments;
  std::string Output;
  bool Json = false;
};

const bool registered = registerCliCommand([] { return std::make_unique<FiltersCommand>(); }) &&
                        registerCliCommand([] { return std::make_unique<ApplyCommand>(); });
} // namespace
} // namespace parallax
