// SPDX-License-Identifier: GPL-3.0-or-later
// `parallax geo INPUT --origin lat,lon,h --output OUT.vtp|OUT.csv [--json]`: geo-referenced
// data (GDAL/OGR; CSV lat,lon,h) in a local east-north-up frame (GeographicLib LocalCartesian).
#include "pxCliCommand.h"
#include "pxError.h"
#include "pxGeoFrame.h"
#include "pxGeoReader.h"
#include "pxReaderRegistry.h"
#include "pxReporter.h"

#include <vtkPolyData.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cctype>
#include <filesystem>
#include <ostream>
#include <string>

namespace
{
class GeoCommand : public parallax::CliCommand
{
public:
  CLI::App* setup(CLI::App& app) override
  {
    this->App = app.add_subcommand("geo",
      "Convert geo data (GPX, GeoJSON, DEM/geoid rasters through GDAL; CSV lat,lon,h) to local "
      "east-north-up metres around an origin (WGS84)");
    this->App->add_option("input", this->Input, "Geo data file")->required();
    this->App->add_option(
      "--origin", this->Origin, "Origin lat,lon,h (degrees, metres; default: the first point)");
    this->App->add_option("-o,--output", this->Output, "OUT.vtp or OUT.csv (header x,y,z)");
    this->App->add_option("--utm",
      this->Utm,
      "CSV input in UTM: ZONE and hemisphere such as 33N or 10N (header easting,northing,h)");
    this->App->add_flag("--json", this->Json, "Print a JSON summary (origin, counts, bounds)");
    return this->App;
  }

  int run(std::ostream& out, std::ostream&, parallax::Reporter& reporter) override
  {
    std::string ext;
    if (!this->Output.empty())
    {
      ext = parallax::ReaderRegistry::extensionOf(this->Output);
      if (ext != ".vtp" && ext != ".csv")
      {
        throw parallax::Error(this->Output, "the output must be .vtp or .csv, not '" + ext + "'");
      }
      if (!std::filesystem::is_directory(std::filesystem::absolute(this->Output).parent_path()))
      {
        throw parallax::Error(this->Output, "the output folder does not exist");
      }
    }
    else if (!this->Json)
    {
      throw parallax::Error("geo", "give --output OUT.vtp|OUT.csv or --json");
    }
    const parallax::GeoData data =
      this->Utm.empty() ? parallax::GeoData::read(this->Input) : readUtm(this->Input, this->Utm);
    const parallax::GeoFrame frame =
      this->Origin.empty() ? data.defaultFrame()
                           : parallax::GeoFrame(parallax::GeoFrame::parse(this->Origin));
    vtkSmartPointer<vtkPolyData> local = data.toLocal(frame);
    if (ext == ".csv")
    {
      parallax::GeoData::writeCsv(local, this->Output);
    }
    else if (ext == ".vtp")
    {
      parallax::GeoData::writeVtp(local, this->Output);
    }
    if (!this->Output.empty())
    {
      reporter.info("wrote " + this->Output);
    }
    if (this->Json)
    {
      double b[6];
      local->GetBounds(b);
      const parallax::GeoPoint& o = frame.origin();
      nlohmann::json j{ { "file", this->Input },
        { "driver", data.Driver },
        { "kind", data.Type == parallax::GeoData::Kind::Raster ? "raster" : "vector" },
        { "origin", { o.Lat, o.Lon, o.Height } },
        { "points", local->GetNumberOfPoints() },
        { "vertices", static_cast<long long>(data.Vertices.size()) },
        { "lines", static_cast<long long>(data.Lines.size()) },
        { "polygons", static_cast<long long>(data.Polygons.size()) },
        { "bounds", { b[0], b[1], b[2], b[3], b[4], b[5] } } };
      if (data.Type == parallax::GeoData::Kind::Raster)
      {
        j["columns"] = data.Columns;
        j["rows"] = data.Rows;
      }
      if (!this->Output.empty())
      {
        j["output"] = this->Output;
      }
      out << j.dump(2) << "\n";
    }
    return 0;
  }

private:
  CLI::App* App = nullptr;
  static parallax::GeoData readUtm(const std::string& input, const std::string& zone)
  {
    const char hemisphere = zone.empty() ? ' ' : static_cast<char>(std::toupper(zone.back()));
    int number = 0;
    std::size_t used = 0;
    try
    {
      number = std::stoi(zone.substr(0, zone.size() - 1), &used);
    }
    catch (const std::exception&)
    {
      used = 0;
    }
    if ((hemisphere != 'N' && hemisphere != 'S') || used + 1 != zone.size())
    {
      throw parallax::Error("--utm", "expected ZONE and N or S such as 33N, got '" + zone + "'");
    }
    return parallax::GeoData::readUtmCsv(input, number, hemisphere == 'N');
  }

  std::string Input, Origin, Output, Utm;
  bool Json = false;
};

const bool registered = parallax::registerCliCommand([] { return std::make_unique<GeoCommand>(); });
} // namespace
