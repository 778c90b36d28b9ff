// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxMeasure_h
#define pxMeasure_h

#include "ParallaxExplorationModule.h"

#include <array>
#include <string>

class vtkDataSet;

namespace parallax
{
/**
 * Distance and angle measurement, shared by `parallax measure` and the GUI's measurement
 * widgets (vtkDistanceWidget, vtkAngleWidget).
 */
struct PARALLAXEXPLORATION_EXPORT Measure
{
  using Point = std::array<double, 3>;

  /**
   * A point given as "x,y,z" (world coordinates) or "id:N" / "N" (point N of data; data may
   * be null when only coordinates are used). option names the argument in errors. Throws
   * parallax::Error (bad syntax, no data for an id, id out of range).
   */
  static Point point(vtkDataSet* data, const std::string& text, const std::string& option);
  /** Euclidean distance |b - a|. */
  static double distance(const Point& a, const Point& b);
  /**
   * The angle at vertex between the rays to a and c, in degrees (0..180). Throws
   * parallax::Error when a or c coincides with the vertex.
   */
  static double angleDegrees(const Point& a, const Point& vertex, const Point& c);
};
} // namespace parallax

#endif
