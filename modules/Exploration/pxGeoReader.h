// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxGeoReader_h
#define pxGeoReader_h

#include "ParallaxExplorationModule.h"

#include "pxGeoFrame.h"

#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <string>
#include <vector>

class vtkPolyData;

namespace parallax
{
/**
 * Geo-referenced data in WGS84 latitude, longitude and ellipsoidal height, read through
 * GDAL/OGR: vector data (GPX waypoints, routes and tracks, GeoJSON points, lines and polygons,
 * CSV with the header lat,lon,h) and raster grids (DEMs, geoid grids such as GTX, GeoTIFF).
 * Coordinates in another CRS (a DEM in UTM) are transformed to WGS84 by OGR. toLocal() puts
 * everything into a GeoFrame's east-north-up metres.
 */
struct PARALLAXEXPLORATION_EXPORT GeoData
{
  enum class Kind
  {
    Vector,
    Raster
  };
  Kind Type = Kind::Vector;
  std::string File;
  std::string Driver; // GDAL's short driver name ("GPX", "GeoJSON", "CSV", "USGSDEM", "GTX")
  /** Every vertex, in file order (raster: row-major nodes, top row first). */
  std::vector<GeoPoint> Points;
  /** Point features, polylines and polygons (outer rings) as indices into Points. */
  std::vector<vtkIdType> Vertices;
  std::vector<std::vector<vtkIdType>> Lines;
  std::vector<std::vector<vtkIdType>> Polygons;
  /** Raster: grid size, the band's value per node and which nodes hold data. */
  int Columns = 0;
  int Rows = 0;
  std::vector<double> Values;
  std::vector<unsigned char> Valid;
  std::string ValueName; // "elevation", "geoid_undulation", or the band's description

  /** The extensions the reader registry hands to GeoData (.gpx .geojson .dem .gtx). */
  static std::vector<std::string> extensions();
  /** Read any GDAL/OGR dataset (and CSV with the header lat,lon,h). Throws parallax::Error. */
  static GeoData read(const std::string& path);
  /**
   * CSV with the header easting,northing,h in UTM zone (1..60) of the northern or southern
   * hemisphere, converted with GeographicLib's UTMUPS. Throws parallax::Error.
   */
  static GeoData readUtmCsv(const std::string& path, int zone, bool north);

  /** A frame around the first point (what the reader registry uses). */
  GeoFrame defaultFrame() const;
  /**
   * Points in frame's east-north-up metres: vertices, lines and polygons as cells (raster: a
   * quad surface over the valid nodes, the band value as a point array ValueName), and the
   * point arrays Latitude, Longitude and Height.
   */
  vtkSmartPointer<vtkPolyData> toLocal(const GeoFrame& frame) const;

  /** Write poly as VTK XML (.vtp), atomically. Throws parallax::Error. */
  static void writeVtp(vtkPolyData* poly, const std::string& path);
  /** Write the points of poly as CSV with the header x,y,z (millimetres), atomically. */
  static void writeCsv(vtkPolyData* poly, const std::string& path);
};
} // namespace parallax

#endif
