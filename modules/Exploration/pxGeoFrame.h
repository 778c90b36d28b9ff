// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxGeoFrame_h
#define pxGeoFrame_h

#include "ParallaxExplorationModule.h"

#include <array>
#include <memory>
#include <string>

namespace parallax
{
/** Latitude and longitude in degrees, height in metres above the WGS84 ellipsoid. */
struct PARALLAXEXPLORATION_EXPORT GeoPoint
{
  double Lat = 0.0;
  double Lon = 0.0;
  double Height = 0.0;
};

/** A UTM/UPS position (GeographicLib's UTMUPS; zone 0 = UPS). */
struct PARALLAXEXPLORATION_EXPORT UtmPoint
{
  int Zone = 0;
  bool North = true;
  double Easting = 0.0;
  double Northing = 0.0;
};

/** The solution of a geodesic problem on WGS84 (GeographicLib's Geodesic). */
struct PARALLAXEXPLORATION_EXPORT GeodesicLine
{
  double Lat1 = 0, Lon1 = 0, Azi1 = 0; // degrees
  double Lat2 = 0, Lon2 = 0, Azi2 = 0; // degrees
  double S12 = 0;                      // metres
  double A12 = 0;                      // arc length on the auxiliary sphere, degrees
  double M12 = 0;                      // reduced length, metres
  double Area12 = 0;                   // area under the geodesic, square metres
};

/**
 * A local east-north-up frame on the WGS84 ellipsoid around an origin (GeographicLib's
 * LocalCartesian): x east, y north, z up, in metres; the frame every geo-referenced dataset is
 * put into so that tracks, terrain and other data share one metric scene. The static helpers
 * wrap GeographicLib's Geocentric, UTMUPS, Geodesic and Geoid for the same ellipsoid.
 */
class PARALLAXEXPLORATION_EXPORT GeoFrame
{
public:
  explicit GeoFrame(const GeoPoint& origin);
  ~GeoFrame();
  GeoFrame(const GeoFrame& other);
  GeoFrame& operator=(const GeoFrame& other);

  const GeoPoint& origin() const { return this->Origin; }
  /** East, north, up of p in metres. */
  std::array<double, 3> toLocal(const GeoPoint& p) const;
  GeoPoint toGeodetic(const std::array<double, 3>& enu) const;

  /** Earth-centred, earth-fixed X, Y, Z (metres). */
  static std::array<double, 3> toGeocentric(const GeoPoint& p);
  static GeoPoint fromGeocentric(const std::array<double, 3>& xyz);
  /** The standard UTM zone (UPS near the poles). */
  static UtmPoint toUtm(const GeoPoint& p);
  static GeoPoint fromUtm(const UtmPoint& utm, double height = 0.0);
  static GeodesicLine inverse(double lat1, double lon1, double lat2, double lon2);
  static GeodesicLine direct(double lat1, double lon1, double azi1, double s12);

  /**
   * Height of the geoid above the ellipsoid (metres) from GeographicLib's geoid data named
   * model ("egm96-5", "egm2008-1", ...) in GeographicLib's data folder or
   * $GEOGRAPHICLIB_GEOID_PATH. Throws parallax::Error saying where the data was looked for
   * and how to install it when it is not there (Debian 12 does not package it).
   */
  static double geoidHeight(double lat, double lon, const std::string& model = "egm96-5");
  /** Parse "lat,lon,h" (h optional, default 0). Throws parallax::Error. */
  static GeoPoint parse(const std::string& text, const std::string& what = "--origin");

private:
  struct Impl;
  GeoPoint Origin;
  std::unique_ptr<Impl> P;
};
} // namespace parallax

#endif
