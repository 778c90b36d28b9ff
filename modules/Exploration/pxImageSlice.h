// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxImageSlice_h
#define pxImageSlice_h

#include "ParallaxExplorationModule.h"

#include <vtkSmartPointer.h>

#include <array>
#include <string>

class vtkDataSet;
class vtkImageData;
class vtkImageSlice;
class vtkPolyData;
class vtkScalarsToColors;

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
  /** Throws parallax::Error (as cut() does) when the plane misses data's bounds. */
  void check(vtkDataSet* data) const;
  /**
   * The slice of an image as VTK draws image slices: a vtkImageSlice with a
   * vtkImageResliceMapper on the plane (linear interpolation between the voxel layers, the
   * same values as cut()), coloured through table (its range used). array: the point array
   * shown ("" = the active scalars). The app's and `parallax render`'s axis slices of volumes.
   * Throws parallax::Error when the plane misses the image or the array does not exist.
   */
  vtkSmartPointer<vtkImageSlice> imageSlice(vtkImageData* image,
    const std::string& array,
    vtkScalarsToColors* table) const;
  /** Put a slice made by imageSlice() on this plane (a drag). */
  void moveImageSlice(vtkImageSlice* slice) const;
  bool operator==(const SliceSpec& o) const
  {
    return Oblique == o.Oblique && (Oblique ? Origin == o.Origin && Normal == o.Normal
                                            : Axis == o.Axis && Position == o.Position);
  }
};
} // namespace parallax

#endif
