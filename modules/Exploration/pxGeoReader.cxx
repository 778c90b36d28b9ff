// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxGeoReader.h"

#include "pxAtomicFile.h"
#include "pxError.h"

#include <cpl_conv.h>
#include <cpl_error.h>
#include <gdal.h>
#include <gdal_priv.h>
#include <ogr_geometry.h>
#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <mutex>
#include <sstream>

namespace parallax
{
namespace
{
void initialiseGdal()
{
  static std::once_flag once;
  std::call_once(once,
    []
    {
      GDALAllRegister();
      // Keep GDAL quiet on stderr: its messages become parallax::Error reasons instead.
      CPLSetErrorHandler(CPLQuietErrorHandler);
    });
}

std::string gdalMessage(const std::string& fallback)
{
  const char* msg = CPLGetLastErrorMsg();
  return msg && *msg ? std::string(msg) : fallback;
}

std::string lower(std::string s)
{
  std::transform(s.begin(),
    s.end(),
    s.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

struct DatasetCloser
{
  void operator()(GDALDataset* d) const { GDALClose(d); }
};
using DatasetPtr = std::unique_ptr<GDALDataset, DatasetCloser>;

/** WGS84 with x = longitude, y = latitude. */
OGRSpatialReference wgs84()
{
  OGRSpatialReference srs;
  srs.SetWellKnownGeogCS("WGS84");
  srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  return srs;
}

struct Transform
{
  std::unique_ptr<OGRCoordinateTransformation> T;
  bool Identity = true;

  Transform(const OGRSpatialReference* source, const std::string& path)
  {
    if (!source)
    {
      return; // no CRS: GPX, GeoJSON and CSV are WGS84 longitude/latitude by definition
    }
    OGRSpatialReference from(*source);
    from.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    OGRSpatialReference to = wgs84();
    if (from.IsSame(&to))
    {
      return;
    }
    this->T.reset(OGRCreateCoordinateTransformation(&from, &to));
    if (!this->T)
    {
      throw Error(path,
        "its coordinate system cannot be transformed to WGS84: " +
          gdalMessage("no transformation found"));
    }
    this->Identity = false;
  }

  GeoPoint operator()(double x, double y, double z) const
  {
    if (!this->Identity && !this->T->Transform(1, &x, &y, &z))
    {
      throw Error("geo",
        "coordinate transformation failed for " + std::to_string(x) + ", " + std::to_string(y));
    }
    return GeoPoint{ y, x, z };
  }
};

void addGeometry(GeoData& data, const OGRGeometry* g, const Transform& t)
{
  if (!g)
  {
    return;
  }
  const auto type = wkbFlatten(g->getGeometryType());
  auto addCurve = [&](const OGRSimpleCurve* c, bool ring)
  {
    std::vector<vtkIdType> ids;
    const int n = c->getNumPoints() - (ring && c->get_IsClosed() ? 1 : 0);
    for (int i = 0; i < n; ++i)
    {
      ids.push_back(static_cast<vtkIdType>(data.Points.size()));
      data.Points.push_back(t(c->getX(i), c->getY(i), c->getZ(i)));
    }
    return ids;
  };
  switch (type)
  {
    case wkbPoint:
    {
      const auto* p = g->toPoint();
      data.Vertices.push_back(static_cast<vtkIdType>(data.Points.size()));
      data.Points.push_back(t(p->getX(), p->getY(), p->getZ()));
      break;
    }
    case wkbLineString:
      data.Lines.push_back(addCurve(g->toLineString(), false));
      break;
    case wkbPolygon:
    {
      const OGRLinearRing* ring = g->toPolygon()->getExteriorRing();
      if (ring)
      {
        data.Polygons.push_back(addCurve(ring, true));
      }
      break;
    }
    case wkbMultiPoint:
    case wkbMultiLineString:
    case wkbMultiPolygon:
    case wkbGeometryCollection:
      for (const OGRGeometry* part : *g->toGeometryCollection())
      {
        addGeometry(data, part, t);
      }
      break;
    default:
      throw Error(
        data.File, std::string("unsupported geometry type ") + OGRGeometryTypeToName(type));
  }
}

/** CSV lat,lon,h; or, with utm, easting,northing,h in that UTM zone (GeographicLib UTMUPS). */
void readCsv(GeoData& data, const std::string& path, const UtmPoint* utm)
{
  const std::string expected = utm ? "easting,northing,h" : "lat,lon,h";
  std::ifstream in(path);
  std::string header;
  std::getline(in, header);
  header.erase(
    std::remove_if(header.begin(),
      header.end(),
      [](unsigned char c) { return std::isspace(c) || c == 0xEF || c == 0xBB || c == 0xBF; }),
    header.end());
  if (lower(header) != expected)
  {
    throw Error(path,
      "a geo CSV needs the header '" + expected + "' (" +
        (utm ? "metres in the UTM zone" : "degrees, degrees, metres") + "), got '" + header + "'");
  }
  std::size_t rows = 0;
  for (std::string line; std::getline(in, line);)
  {
    rows += line.find_first_not_of(" \t\r") != std::string::npos;
  }
  const char* options[] = { utm ? "X_POSSIBLE_NAMES=easting" : "X_POSSIBLE_NAMES=lon",
    utm ? "Y_POSSIBLE_NAMES=northing" : "Y_POSSIBLE_NAMES=lat",
    "Z_POSSIBLE_NAMES=h",
    "KEEP_GEOM_COLUMNS=NO",
    nullptr };
  const char* drivers[] = { "CSV", nullptr };
  DatasetPtr ds(static_cast<GDALDataset*>(
    GDALOpenEx(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, drivers, options, nullptr)));
  if (!ds || ds->GetLayerCount() < 1)
  {
    throw Error(path, "cannot be read as CSV: " + gdalMessage("GDAL's CSV driver failed"));
  }
  data.Driver = "CSV";
  OGRLayer* layer = ds->GetLayer(0);
  layer->ResetReading();
  std::size_t row = 0;
  Transform identity(nullptr, path);
  while (OGRFeature* f = layer->GetNextFeature())
  {
    std::unique_ptr<OGRFeature> feature(f);
    ++row;
    const OGRGeometry* g = feature->GetGeometryRef();
    const auto* p = g ? g->toPoint() : nullptr;
    if (!p || p->IsEmpty() || !p->Is3D() || !std::isfinite(p->getX()) || !std::isfinite(p->getY()))
    {
      throw Error(path, "row " + std::to_string(row + 1) + ": expected three numbers " + expected);
    }
    if (utm)
    {
      UtmPoint u = *utm;
      u.Easting = p->getX();
      u.Northing = p->getY();
      data.Vertices.push_back(static_cast<vtkIdType>(data.Points.size()));
      try
      {
        data.Points.push_back(GeoFrame::fromUtm(u, p->getZ()));
      }
      catch (const Error& e)
      {
        throw Error(path, "row " + std::to_string(row + 1) + ": " + e.reason());
      }
      continue;
    }
    if (std::abs(p->getY()) > 90.0)
    {
      throw Error(path,
        "row " + std::to_string(row + 1) + ": latitude " + std::to_string(p->getY()) +
          " is outside -90..90");
    }
    addGeometry(data, p, identity);
  }
  if (row != rows || row == 0)
  {
    throw Error(path,
      "expected " + std::to_string(rows) + " data rows with " + expected + ", read " +
        std::to_string(row));
  }
}

void readVector(GeoData& data, GDALDataset& ds)
{
  const std::string driver = data.Driver;
  for (int i = 0; i < ds.GetLayerCount(); ++i)
  {
    OGRLayer* layer = ds.GetLayer(i);
    const std::string name = layer->GetName();
    // GPX: track_points and route_points repeat the vertices of tracks and routes.
    if (driver == "GPX" && (name == "track_points" || name == "route_points"))
    {
      continue;
    }
    Transform t(layer->GetSpatialRef(), data.File);
    layer->ResetReading();
    while (OGRFeature* f = layer->GetNextFeature())
    {
      std::unique_ptr<OGRFeature> feature(f);
      addGeometry(data, feature->GetGeometryRef(), t);
    }
  }
}

void readRaster(GeoData& data, GDALDataset& ds)
{
  data.Type = GeoData::Kind::Raster;
  data.Columns = ds.GetRasterXSize();
  data.Rows = ds.GetRasterYSize();
  if (data.Columns < 2 || data.Rows < 2)
  {
    throw Error(data.File, "the raster has fewer than 2 x 2 nodes");
  }
  double gt[6];
  if (ds.GetGeoTransform(gt) != CE_None)
  {
    throw Error(data.File, "the raster has no geo-transform (not geo-referenced)");
  }
  const OGRSpatialReference* srs = ds.GetSpatialRef();
  if (!srs)
  {
    throw Error(data.File, "the raster has no coordinate reference system");
  }
  Transform t(srs, data.File);
  GDALRasterBand* band = ds.GetRasterBand(1);
  const std::size_t n = static_cast<std::size_t>(data.Columns) * data.Rows;
  data.Values.resize(n);
  if (band->RasterIO(GF_Read,
        0,
        0,
        data.Columns,
        data.Rows,
        data.Values.data(),
        data.Columns,
        data.Rows,
        GDT_Float64,
        0,
        0) != CE_None)
  {
    throw Error(data.File, "cannot read the raster band: " + gdalMessage("I/O error"));
  }
  int hasNoData = 0;
  const double noData = band->GetNoDataValue(&hasNoData);
  const char* description = band->GetDescription();
  data.ValueName = data.Driver == "GTX" ? "geoid_undulation"
                                        : (description && *description ? description : "elevation");
  data.Valid.assign(n, 1);
  data.Points.resize(n);
  // Nodes are pixel centres (GDAL's area convention; point-sampled DEMs report the same).
  for (int r = 0; r < data.Rows; ++r)
  {
    for (int c = 0; c < data.Columns; ++c)
    {
      const std::size_t k = static_cast<std::size_t>(r) * data.Columns + c;
      const double v = data.Values[k];
      if ((hasNoData && v == noData) || !std::isfinite(v))
      {
        data.Valid[k] = 0;
      }
      const double x = gt[0] + (c + 0.5) * gt[1] + (r + 0.5) * gt[2];
      const double y = gt[3] + (c + 0.5) * gt[4] + (r + 0.5) * gt[5];
      GeoPoint p = t(x, y, 0.0);
      p.Height = data.Valid[k] ? v : 0.0;
      data.Points[k] = p;
    }
  }
}
} // namespace

std::vector<std::string> GeoData::extensions()
{
  return { ".gpx", ".geojson", ".dem", ".gtx" };
}

GeoData GeoData::readUtmCsv(const std::string& path, int zone, bool north)
{
  initialiseGdal();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
  {
    throw Error(path, "no such file");
  }
  if (zone < 1 || zone > 60)
  {
    throw Error("--utm", "the UTM zone must be 1..60, got " + std::to_string(zone));
  }
  GeoData data;
  data.File = path;
  UtmPoint utm;
  utm.Zone = zone;
  utm.North = north;
  readCsv(data, path, &utm);
  return data;
}

GeoData GeoData::read(const std::string& path)
{
  initialiseGdal();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
  {
    throw Error(path, "no such file");
  }
  GeoData data;
  data.File = path;
  CPLErrorReset();
  if (lower(std::filesystem::path(path).extension().string()) == ".csv")
  {
    readCsv(data, path, nullptr);
    return data;
  }
  // GPX: the <ele> of every point becomes its z (GDAL keeps 2-D geometries otherwise).
  const bool gpx = lower(std::filesystem::path(path).extension().string()) == ".gpx";
  const char* gpxOptions[] = { "ELE_AS_25D=YES", nullptr };
  struct ConfigGuard
  {
    explicit ConfigGuard(bool on)
    {
      CPLSetThreadLocalConfigOption("GPX_ELE_AS_25D", on ? "YES" : nullptr);
    }
    ~ConfigGuard() { CPLSetThreadLocalConfigOption("GPX_ELE_AS_25D", nullptr); }
  } guard(gpx); // the features are read lazily, so the option stays set until the end
  DatasetPtr ds(static_cast<GDALDataset*>(GDALOpenEx(path.c_str(),
    GDAL_OF_VECTOR | GDAL_OF_RASTER | GDAL_OF_READONLY,
    nullptr,
    gpx ? gpxOptions : nullptr,
    nullptr)));
  if (!ds)
  {
    throw Error(
      path, "GDAL/OGR cannot open it as geo data: " + gdalMessage("no driver recognises the file"));
  }
  data.Driver = ds->GetDriver() ? ds->GetDriver()->GetDescription() : "";
  if (ds->GetRasterCount() > 0)
  {
    readRaster(data, *ds);
  }
  else
  {
    readVector(data, *ds);
  }
  if (data.Points.empty())
  {
    throw Error(path, "contains no points, lines, polygons or raster nodes");
  }
  return data;
}

GeoFrame GeoData::defaultFrame() const
{
  if (this->Points.empty())
  {
    throw Error(this->File, "contains no points");
  }
  if (this->Type == Kind::Raster)
  {
    const std::size_t centre =
      static_cast<std::size_t>(this->Rows / 2) * this->Columns + this->Columns / 2;
    GeoPoint o = this->Points[centre];
    o.Height = 0.0;
    return GeoFrame(o);
  }
  return GeoFrame(this->Points.front());
}

vtkSmartPointer<vtkPolyData> GeoData::toLocal(const GeoFrame& frame) const
{
  const auto n = static_cast<vtkIdType>(this->Points.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkDoubleArray> lat, lon, height;
  lat->SetName("Latitude");
  lon->SetName("Longitude");
  height->SetName("Height");
  for (vtkDoubleArray* a : { lat.Get(), lon.Get(), height.Get() })
  {
    a->SetNumberOfTuples(n);
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    const GeoPoint& p = this->Points[static_cast<std::size_t>(i)];
    const auto enu = frame.toLocal(p);
    points->SetPoint(i, enu.data());
    lat->SetValue(i, p.Lat);
    lon->SetValue(i, p.Lon);
    height->SetValue(i, p.Height);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  vtkPointData* pd = poly->GetPointData();
  pd->AddArray(lat);
  pd->AddArray(lon);
  pd->AddArray(height);
  if (this->Type == Kind::Raster)
  {
    vtkNew<vtkCellArray> quads;
    const vtkIdType cols = this->Columns;
    for (int r = 0; r + 1 < this->Rows; ++r)
    {
      for (int c = 0; c + 1 < this->Columns; ++c)
      {
        const vtkIdType a = r * cols + c;
        const vtkIdType ids[4] = { a, a + cols, a + cols + 1, a + 1 };
        if (this->Valid[ids[0]] && this->Valid[ids[1]] && this->Valid[ids[2]] &&
            this->Valid[ids[3]])
        {
          quads->InsertNextCell(4, ids);
        }
      }
    }
    poly->SetPolys(quads);
    vtkNew<vtkDoubleArray> values;
    values->SetName(this->ValueName.c_str());
    values->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      values->SetValue(i, this->Values[static_cast<std::size_t>(i)]);
    }
    pd->AddArray(values);
    pd->SetActiveScalars(values->GetName());
    return poly;
  }
  vtkNew<vtkCellArray> verts, lines, polys;
  for (vtkIdType id : this->Vertices)
  {
    verts->InsertNextCell(1, &id);
  }
  for (const auto& line : this->Lines)
  {
    lines->InsertNextCell(static_cast<vtkIdType>(line.size()), line.data());
  }
  for (const auto& polygon : this->Polygons)
  {
    polys->InsertNextCell(static_cast<vtkIdType>(polygon.size()), polygon.data());
  }
  poly->SetVerts(verts);
  poly->SetLines(lines);
  poly->SetPolys(polys);
  return poly;
}
void GeoData::writeVtp(vtkPolyData* poly, const std::string& path)
{
  writeFileAtomically(path,
    [&](const std::string& temp)
    {
      vtkNew<vtkXMLPolyDataWriter> writer;
      writer->SetFileName(temp.c_str());
      writer->SetInputData(poly);
      writer->SetDataModeToAppended();
      writer->EncodeAppendedDataOff();
      if (!writer->Write())
      {
        throw Error(path, "cannot be written as VTK XML poly data");
      }
    });
}

void GeoData::writeCsv(vtkPolyData* poly, const std::string& path)
{
  std::ostringstream csv;
  csv << std::fixed << std::setprecision(4) << "x,y,z\n";
  for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i)
  {
    double p[3];
    poly->GetPoint(i, p);
    for (double& v : p)
    {
      v = std::abs(v) < 5e-5 ? 0.0 : v; // no "-0.0000"
    }
    csv << p[0] << ',' << p[1] << ',' << p[2] << '\n';
  }
  writeTextAtomically(path, csv.str());
}
} // namespace parallax
