// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxGeoImport_h
#define pxGeoImport_h

#include <QString>

namespace parallax
{
namespace gui
{
class MainWindow;

/**
 * Tools > Import geo-referenced data: a GPX track, GeoJSON, a DEM or geoid grid, or a CSV
 * with lat,lon,h, read through GDAL/OGR and put into east-north-up metres around an origin
 * (GeographicLib's LocalCartesian, WGS84) as `parallax geo` does; the result is written as
 * VTK XML (.vtp) and opened in the scene, so several files with the same origin share one
 * metric frame.
 */
class GeoImport
{
public:
  /** The dialogs: the file, the origin (default: the data's first point), the output. */
  static void run(MainWindow& window);
  /**
   * Convert input around origin ("lat,lon,h"; empty: the first point) to output (.vtp) and
   * open it. False with the reason in why (the file and what is wrong).
   */
  static bool import(MainWindow& window,
    const QString& input,
    const QString& origin,
    const QString& output,
    QString* why = nullptr);
};
} // namespace gui
} // namespace parallax

#endif
