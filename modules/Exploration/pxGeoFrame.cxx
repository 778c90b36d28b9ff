// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxGeoFrame.h"

#include "pxError.h"

#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/Geoid.hpp>
#include <GeographicLib/LocalCartesian.hpp>
#include <GeographicLib/UTMUPS.hpp>

#include <cmath>
#include <sstream>
#include <vector>

namespace parallax
{
struct GeoFrame::Impl
{
  GeographicLib::LocalCartesian Local;
};

GeoFrame::GeoFrame(const GeoPoint& origin)
  : Origin(origin)
  , P(std::make_unique<Impl>())
{
  if (!(std::abs(origin.Lat) <= 90.0) || !std::isfinite(origin.Lon) ||
      !std::isfinite(origin.Height))
  {
    std::ostringstream what;
    what << "invalid origin " << origin.Lat << "," << origin.Lon << "," << origin.Height
         << " (latitude must be within -90..90 degrees)";
    throw Error("geo", what.str());
  }
  this->P->Local = GeographicLib::LocalCartesian(
    origin.Lat, origin.Lon, origin.Height, GeographicLib::Geocentric::WGS84());
}

GeoFrame::~GeoFrame() = default;

GeoFrame::GeoFrame(const GeoFrame& other)
  : Origin(other.Origin)
  , P(std::make_unique<Impl>(*other.P))
{
}

GeoFrame& GeoFrame::operator=(const GeoFrame& other)
{
  this->Origin = other.Origin;
  *this->P = *other.P;
  return *this;
}

std::array<double, 3> GeoFrame::toLocal(const GeoPoint& p) const
{
  std::array<double, 3> enu{};
  this->P->Local.Forward(p.Lat, p.Lon, p.Height, enu[0], enu[1], enu[2]);
  return enu;
}

GeoPoint GeoFrame::toGeodetic(const std::array<double, 3>& enu) const
{
  GeoPoint p;
  this->P->Local.Reverse(enu[0], enu[1], enu[2], p.Lat, p.Lon, p.Height);
  return p;
}

std::array<double, 3> GeoFrame::toGeocentric(const GeoPoint& p)
{
  std::array<double, 3> xyz{};
  GeographicLib::Geocentric::WGS84().Forward(p.Lat, p.Lon, p.Height, xyz[0], xyz[1], xyz[2]);
  return xyz;
}

GeoPoint GeoFrame::fromGeocentric(const std::array<double, 3>& xyz)
{
  GeoPoint p;
  GeographicLib::Geocentric::WGS84().Reverse(xyz[0], xyz[1], xyz[2], p.Lat, p.Lon, p.Height);
  return p;
}

UtmPoint GeoFrame::toUtm(const GeoPoint& p)
{
  UtmPoint u;
  try
  {
    GeographicLib::UTMUPS::Forward(p.Lat, p.Lon, u.Zone, u.North, u.Easting, u.Northing);
  }
  catch (const GeographicLib::GeographicErr& e)
  {
    throw Error("UTM", e.what());
  }
  return u;
}

GeoPoint GeoFrame::fromUtm(const UtmPoint& utm, double height)
{
  GeoPoint p;
  p.Height = height;
  try
  {
    GeographicLib::UTMUPS::Reverse(utm.Zone, utm.North, utm.Easting, utm.Northing, p.Lat, p.Lon);
  }
  catch (const GeographicLib::GeographicErr& e)
  {
    throw Error("UTM", e.what());
  }
  return p;
}

GeodesicLine GeoFrame::inverse(double lat1, double lon1, double lat2, double lon2)
{
  GeodesicLine g;
  g.Lat1 = lat1;
  g.Lon1 = lon1;
  g.Lat2 = lat2;
  g.Lon2 = lon2;
  const auto& geod = GeographicLib::Geodesic::WGS84();
  double mm12 = 0, mm21 = 0; // the geodesic scales, not reported
  g.A12 = geod.Inverse(lat1, lon1, lat2, lon2, g.S12, g.Azi1, g.Azi2, g.M12, mm12, mm21, g.Area12);
  return g;
}

GeodesicLine GeoFrame::direct(double lat1, double lon1, double azi1, double s12)
{
  GeodesicLine g;
  g.Lat1 = lat1;
  g.Lon1 = lon1;
  g.Azi1 = azi1;
  g.S12 = s12;
  const auto& geod = GeographicLib::Geodesic::WGS84();
  double mm12 = 0, mm21 = 0;
  g.A12 = geod.Direct(lat1, lon1, azi1, s12, g.Lat2, g.Lon2, g.Azi2, g.M12, mm12, mm21, g.Area12);
  return g;
}

double GeoFrame::geoidHeight(double lat, double lon, const std::string& model)
{
  const std::string folder = GeographicLib::Geoid::DefaultGeoidPath();
  try
  {
    const GeographicLib::Geoid geoid(model, folder);
    return geoid(lat, lon);
  }
  catch (const GeographicLib::GeographicErr& e)
  {
    throw Error("geoid " + model,
      std::string("GeographicLib's geoid data is not available (") + e.what() +
        "); Debian 12 does not package it: install it with 'geographiclib-get-geoids " + model +
        "' or set GEOGRAPHICLIB_GEOID_PATH to a folder with " + model + ".pgm (looked in " +
        folder + ")");
  }
}

GeoPoint GeoFrame::parse(const std::string& text, const std::string& what)
{
  std::vector<double> v;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
  {
    try
    {
      std::size_t used = 0;
      v.push_back(std::stod(item, &used));
      if (used != item.size())
      {
        throw std::invalid_argument(item);
      }
    }
    catch (const std::exception&)
    {
      throw Error(what, "expected lat,lon[,h] in degrees and metres, got '" + text + "'");
    }
  }
  if (v.size() < 2 || v.size() > 3 || std::abs(v[0]) > 90.0 || !std::isfinite(v[1]))
  {
    throw Error(
      what, "expected lat,lon[,h] in degrees and metres with |lat| <= 90, got '" + text + "'");
  }
  return GeoPoint{ v[0], v[1], v.size() == 3 ? v[2] : 0.0 };
}
} // namespace parallax
