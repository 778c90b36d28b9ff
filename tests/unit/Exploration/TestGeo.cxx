// SPDX-License-Identifier: GPL-3.0-or-later
// Geo conversions against GeographicLib's published test vectors (GeodTest-100.dat,
// geocentric_wgs84.dat in ../shared/data/datasets/geo) and a closed-form ENU reference; the
// GDAL/OGR readers against the counts in PROVENANCE.md.
#include "pxError.h"
#include "pxGeoFrame.h"
#include "pxGeoReader.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

using namespace parallax;

namespace
{
const std::string Geo = PARALLAX_SHARED_DATA_DIR "/datasets/geo/";

#define REQUIRE_SHARED(path)                                                                       \
  if (!std::filesystem::exists(path))                                                              \
  {                                                                                                \
    GTEST_SKIP() << "shared data file missing: " << (path);                                        \
  }

std::vector<std::vector<double>> rows(const std::string& path)
{
  std::vector<std::vector<double>> out;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);)
  {
    std::istringstream s(line);
    std::vector<double> r;
    for (double v; s >> v;)
    {
      r.push_back(v);
    }
    if (!r.empty())
    {
      out.push_back(r);
    }
  }
  return out;
}

constexpr double Pi = 3.14159265358979323846;
constexpr double A = 6378137.0;
constexpr double F = 1.0 / 298.257223563;

/** WGS84 geodetic to ECEF, the textbook closed form (independent of GeographicLib). */
std::array<double, 3> ecef(double latDeg, double lonDeg, double h)
{
  const double e2 = F * (2 - F);
  const double lat = latDeg * Pi / 180, lon = lonDeg * Pi / 180;
  const double n = A / std::sqrt(1 - e2 * std::sin(lat) * std::sin(lat));
  return { (n + h) * std::cos(lat) * std::cos(lon),
    (n + h) * std::cos(lat) * std::sin(lon),
    (n * (1 - e2) + h) * std::sin(lat) };
}

/** ENU of ECEF point x around origin (lat0, lon0, h0): the rotation of the ECEF difference. */
std::array<double, 3> enu(const std::array<double, 3>& x, double lat0, double lon0, double h0)
{
  const auto o = ecef(lat0, lon0, h0);
  const double d[3] = { x[0] - o[0], x[1] - o[1], x[2] - o[2] };
  const double lat = lat0 * Pi / 180, lon = lon0 * Pi / 180;
  const double sl = std::sin(lat), cl = std::cos(lat), so = std::sin(lon), co = std::cos(lon);
  return { -so * d[0] + co * d[1],
    -sl * co * d[0] - sl * so * d[1] + cl * d[2],
    cl * co * d[0] + cl * so * d[1] + sl * d[2] };
}
} // namespace

TEST(Geo, GeodesicInverseAndDirectMatchGeodTest)
{
  const std::string path = Geo + "GeodTest-100.dat";
  REQUIRE_SHARED(path);
  const auto data = rows(path);
  ASSERT_EQ(data.size(), 100u);
  for (const auto& r : data)
  {
    ASSERT_EQ(r.size(), 10u);
    const GeodesicLine inv = GeoFrame::inverse(r[0], r[1], r[3], r[4]);
    EXPECT_NEAR(inv.S12, r[6], 1e-3) << "s12 of " << r[0] << "," << r[1];
    EXPECT_NEAR(inv.A12, r[7], 1e-9);
    EXPECT_NEAR(inv.M12, r[8], 1e-3);
    const GeodesicLine dir = GeoFrame::direct(r[0], r[1], r[2], r[6]);
    // Positions to a millimetre on the ground.
    const double metresPerDegree = Pi / 180 * A;
    EXPECT_NEAR((dir.Lat2 - r[3]) * metresPerDegree, 0.0, 1e-3);
    EXPECT_NEAR(
      std::remainder(dir.Lon2 - r[4], 360.0) * metresPerDegree * std::cos(r[3] * Pi / 180),
      0.0,
      1e-3);
    EXPECT_NEAR(std::remainder(dir.Azi2 - r[5], 360.0), 0.0, 1e-8);
    EXPECT_NEAR(dir.M12, r[8], 1e-3);
    EXPECT_NEAR(dir.Area12, r[9], std::max(1.0, std::abs(r[9]) * 1e-9));
  }
}

TEST(Geo, GeocentricMatchesTestVectors)
{
  const std::string path = Geo + "geocentric_wgs84.dat";
  REQUIRE_SHARED(path);
  const auto data = rows(path);
  ASSERT_EQ(data.size(), 105u);
  for (const auto& r : data)
  {
    ASSERT_EQ(r.size(), 9u);
    const auto xyz = GeoFrame::toGeocentric({ r[0], r[1], r[2] });
    for (int i = 0; i < 3; ++i)
    {
      // Millimetres, or the last bits of a double for the vectors far out in space.
      EXPECT_NEAR(xyz[i], r[3 + i], std::max(1e-3, std::abs(r[3 + i]) * 1e-15))
        << r[0] << " " << r[1] << " " << r[2];
    }
    const GeoPoint back = GeoFrame::fromGeocentric({ r[3], r[4], r[5] });
    EXPECT_NEAR(back.Lat, r[6], 1e-9);
    if (std::abs(r[6]) < 90.0)
    {
      EXPECT_NEAR(std::remainder(back.Lon - r[7], 360.0), 0.0, 1e-9);
    }
    EXPECT_NEAR(back.Height, r[8], std::max(1e-3, std::abs(r[8]) * 1e-15));
  }
}

TEST(Geo, LocalCartesianEqualsRotatedGeocentricDifference)
{
  const std::string path = Geo + "geocentric_wgs84.dat";
  REQUIRE_SHARED(path);
  const GeoPoint origin{ 46.4330, 13.7430, 1615.0 }; // near Mojstrovka
  const GeoFrame frame(origin);
  for (const auto& r : rows(path))
  {
    if (std::abs(r[2]) > 1e7)
    {
      continue; // the closed-form reference loses its millimetres far out in space
    }
    const auto local = frame.toLocal({ r[0], r[1], r[2] });
    const auto reference = enu({ r[3], r[4], r[5] }, origin.Lat, origin.Lon, origin.Height);
    for (int i = 0; i < 3; ++i)
    {
      EXPECT_NEAR(local[i], reference[i], 1e-3) << r[0] << " " << r[1] << " " << r[2];
    }
    const GeoPoint back = frame.toGeodetic(local);
    EXPECT_NEAR(back.Height, r[2], 1e-3);
  }
  const auto zero = frame.toLocal(origin);
  EXPECT_NEAR(std::abs(zero[0]) + std::abs(zero[1]) + std::abs(zero[2]), 0.0, 1e-9);
}

TEST(Geo, UtmCentralMeridianAndRoundTrip)
{
  // On a zone's central meridian at the equator: easting 500 km (false easting), northing 0.
  const UtmPoint u = GeoFrame::toUtm({ 0.0, 3.0, 0.0 });
  EXPECT_EQ(u.Zone, 31);
  EXPECT_TRUE(u.North);
  EXPECT_NEAR(u.Easting, 500000.0, 1e-6);
  EXPECT_NEAR(u.Northing, 0.0, 1e-6);
  // Mount St. Helens lies in UTM zone 10 (PROVENANCE of SainteHelens.dem).
  const UtmPoint h = GeoFrame::toUtm({ 46.1912, -122.1944, 0.0 });
  EXPECT_EQ(h.Zone, 10);
  const GeoPoint back = GeoFrame::fromUtm(h);
  EXPECT_NEAR(back.Lat, 46.1912, 1e-9);
  EXPECT_NEAR(back.Lon, -122.1944, 1e-9);
  EXPECT_THROW(GeoFrame::fromUtm({ 61, true, 500000, 0 }), Error);
}

TEST(Geo, GeoidNeedsDataAndSaysSo)
{
  try
  {
    const double n = GeoFrame::geoidHeight(46.43, 13.74);
    // Installed: EGM96 near the Julian Alps is about +47 m.
    EXPECT_NEAR(n, 47.0, 5.0);
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("geographiclib-get-geoids"), std::string::npos)
      << e.what();
  }
}

TEST(Geo, ParseOrigin)
{
  const GeoPoint p = GeoFrame::parse("46.5,13.75,1600");
  EXPECT_DOUBLE_EQ(p.Lat, 46.5);
  EXPECT_DOUBLE_EQ(p.Lon, 13.75);
  EXPECT_DOUBLE_EQ(p.Height, 1600);
  EXPECT_DOUBLE_EQ(GeoFrame::parse("1,2").Height, 0.0);
  EXPECT_THROW(GeoFrame::parse("91,0,0"), Error);
  EXPECT_THROW(GeoFrame::parse("a,b"), Error);
  EXPECT_THROW(GeoFrame::parse("1,2,3,4"), Error);
}

TEST(Geo, GpxTrackThroughOgr)
{
  const std::string path = Geo + "korita-zbevnica.gpx";
  REQUIRE_SHARED(path);
  const GeoData data = GeoData::read(path);
  EXPECT_EQ(data.Driver, "GPX");
  // PROVENANCE: 871 trackpoints, all with elevation, and 2 waypoints; lat 45.368-45.463,
  // lon 14.004-14.168, ele 722-1051 m.
  std::size_t trackPoints = 0;
  for (const auto& line : data.Lines)
  {
    trackPoints += line.size();
  }
  EXPECT_EQ(trackPoints, 871u);
  EXPECT_EQ(data.Vertices.size(), 2u);
  double latLo = 90, latHi = -90, hLo = 1e9, hHi = -1e9;
  for (const auto& line : data.Lines)
  {
    for (vtkIdType id : line)
    {
      const GeoPoint& p = data.Points[static_cast<std::size_t>(id)];
      latLo = std::min(latLo, p.Lat);
      latHi = std::max(latHi, p.Lat);
      hLo = std::min(hLo, p.Height);
      hHi = std::max(hHi, p.Height);
    }
  }
  EXPECT_NEAR(latLo, 45.368, 0.0005);
  EXPECT_NEAR(latHi, 45.463, 0.0005);
  EXPECT_NEAR(hLo, 722, 1.0);
  EXPECT_NEAR(hHi, 1051, 1.0);
  // In a frame at the first point, that point is the origin.
  vtkSmartPointer<vtkPolyData> local = data.toLocal(data.defaultFrame());
  double p0[3];
  local->GetPoint(0, p0);
  EXPECT_NEAR(std::abs(p0[0]) + std::abs(p0[1]) + std::abs(p0[2]), 0.0, 1e-6);
  EXPECT_EQ(local->GetNumberOfPoints(), 873);
}

TEST(Geo, GeoJsonCoastlineAndPlaces)
{
  const std::string coast = Geo + "ne_110m_coastline.json";
  const std::string places = Geo + "ne_110m_populated_places_simple.json";
  REQUIRE_SHARED(coast);
  REQUIRE_SHARED(places);
  // PROVENANCE: 134 LineStrings with 5,128 vertices; 243 Points.
  const GeoData c = GeoData::read(coast);
  EXPECT_EQ(c.Driver, "GeoJSON");
  EXPECT_EQ(c.Lines.size(), 134u);
  EXPECT_EQ(c.Points.size(), 5128u);
  const GeoData p = GeoData::read(places);
  EXPECT_EQ(p.Vertices.size(), 243u);
  EXPECT_TRUE(p.Lines.empty());
}

TEST(Geo, GeoidGridRaster)
{
  const std::string path = Geo + "egm96_15_downsampled.gtx";
  REQUIRE_SHARED(path);
  const GeoData g = GeoData::read(path);
  // PROVENANCE: 180 x 360 nodes about 1 degree apart, EGM96 undulation -106.3 .. +82.6 m.
  EXPECT_EQ(g.Type, GeoData::Kind::Raster);
  EXPECT_EQ(g.Columns, 360);
  EXPECT_EQ(g.Rows, 180);
  double lo = 1e9, hi = -1e9;
  for (std::size_t i = 0; i < g.Values.size(); ++i)
  {
    if (g.Valid[i])
    {
      lo = std::min(lo, g.Values[i]);
      hi = std::max(hi, g.Values[i]);
    }
  }
  EXPECT_NEAR(lo, -106.3, 0.05);
  EXPECT_NEAR(hi, 82.6, 0.05);
  vtkSmartPointer<vtkPolyData> surface = g.toLocal(g.defaultFrame());
  EXPECT_NE(surface->GetPointData()->GetArray("geoid_undulation"), nullptr);
  EXPECT_GT(surface->GetNumberOfPolys(), 0);
}

TEST(Geo, UsgsDemInUtmBecomesLatLon)
{
  const std::string path = Geo + "SainteHelens.dem";
  REQUIRE_SHARED(path);
  const GeoData d = GeoData::read(path);
  EXPECT_EQ(d.Type, GeoData::Kind::Raster);
  double lo = 1e9, hi = -1e9, latLo = 90, latHi = -90;
  for (std::size_t i = 0; i < d.Values.size(); ++i)
  {
    if (d.Valid[i])
    {
      lo = std::min(lo, d.Values[i]);
      hi = std::max(hi, d.Values[i]);
      latLo = std::min(latLo, d.Points[i].Lat);
      latHi = std::max(latHi, d.Points[i].Lat);
    }
  }
  // PROVENANCE: elevation 682-2543 m; the mountain is at 46.19 N, 122.19 W.
  EXPECT_NEAR(lo, 682, 1.0);
  EXPECT_NEAR(hi, 2543, 1.0);
  EXPECT_GT(latHi, 46.19);
  EXPECT_LT(latLo, 46.19);
}

TEST(Geo, CsvRowsInOrder)
{
  const std::string dir = PARALLAX_TEST_OUTPUT_DIR;
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/exploration-geo.csv";
  std::ofstream(path) << "lat,lon,h\n46.43,13.74,1615\n46.44,13.75,2057.5\n-33.9,18.4,0\n";
  const GeoData data = GeoData::read(path);
  ASSERT_EQ(data.Points.size(), 3u);
  EXPECT_DOUBLE_EQ(data.Points[1].Lat, 46.44);
  EXPECT_DOUBLE_EQ(data.Points[1].Lon, 13.75);
  EXPECT_DOUBLE_EQ(data.Points[1].Height, 2057.5);
  EXPECT_DOUBLE_EQ(data.Points[2].Lat, -33.9);
  const std::string bad = dir + "/exploration-geo-bad.csv";
  std::ofstream(bad) << "latitude,longitude\n1,2\n";
  EXPECT_THROW(GeoData::read(bad), Error);
  const std::string badRow = dir + "/exploration-geo-badrow.csv";
  std::ofstream(badRow) << "lat,lon,h\n1,2,3\n1,,3\n";
  EXPECT_THROW(GeoData::read(badRow), Error);
}

TEST(Geo, UtmCsvThroughUtmups)
{
  const std::string dir = PARALLAX_TEST_OUTPUT_DIR;
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/exploration-utm.csv";
  // Zone 31 N: easting 500 km on the central meridian (3 E), northing 0 on the equator.
  std::ofstream(path) << "easting,northing,h\n500000,0,12.5\n";
  const GeoData data = GeoData::readUtmCsv(path, 31, true);
  ASSERT_EQ(data.Points.size(), 1u);
  EXPECT_NEAR(data.Points[0].Lat, 0.0, 1e-12);
  EXPECT_NEAR(data.Points[0].Lon, 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(data.Points[0].Height, 12.5);
  EXPECT_THROW(GeoData::readUtmCsv(path, 61, true), Error);
  EXPECT_THROW(GeoData::read(path), Error); // not the lat,lon,h header
}
