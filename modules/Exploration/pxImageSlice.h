// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxImageSlice_h
#define pxImageSlice_h

#include "ParallaxExplorationModule.h"

#include <vtkSmartPointer.h>

#include <array>
#include <string>

class vtkDataSet;
class vtkPolyData;

namespace parallax
{
/**
 * A slice plane: axis-aligned (axis 0, 1, 2 = x, y, z at a world coordinate) or oblique
 * (through Origin, perpendicular to Normal).
 */
struct PARALLAXEXPLORATION_EXPORT SliceSpec
{
  int Axis = 2;
  double Position = 0.0;
  bool Oblique = false;
  std::array<double, 3> Origin{ 0, 0, 0 };
  std::array<double, 3> Normal{ 0, 0, 1 };

  /**
   * Parse "x:POS", "y:POS", "z:POS" or "oblique:OX,OY,OZ:NX,NY,NZ" (the normal need not be
   * unit length, but not zero). Throws parallax::Error.
   */
  static SliceSpec parse(const std::string& text);
  /** The text parse() reads back to the same plane (17 significant digits). */
  std::string toString() const;
  /** The plane's point and unit normal (axis-aligned planes too). */
  void plane(double origin[3], double normal[3]) const;
  /**
   * The slice of data (any dataset; volumes typically) through the plane: polygons with every
   * point array interpolated linearly (vtkCutter), ready to colour. Throws parallax::Error
   * when the plane misses the data's bounds.
   */
  vtkSmartPointer<vtkPolyData> cut(vtkDataSet* data) const;
  bool operator==(const SliceSpec& o) const
  {
    return Oblique == o.Oblique && (Oblique ? Origin == o.Origin && Normal == o.Normal
                                            : Axis == o.Axis && Position == o.Position);
  }
};
} // namespace parallax

#endif
