// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxImageSlice_h
#define pxImageSlice_h

#include "ParallaxExplorationModule.h"

#include <vtkSmartPointer.h>

#include <string>

class vtkDataSet;
class vtkPolyData;

namespace parallax
{
/** An axis-aligned slice plane: axis 0, 1, 2 (x, y, z) at a world coordinate. */
struct PARALLAXEXPLORATION_EXPORT SliceSpec
{
  int Axis = 2;
  double Position = 0.0;

  /** Parse "x:POS", "y:POS" or "z:POS". Throws parallax::Error. */
  static SliceSpec parse(const std::string& text);
  /**
   * The slice of data (any dataset; volumes typically) through the plane: polygons with every
   * point array interpolated linearly (vtkCutter), ready to colour. Throws parallax::Error
   * when the plane misses the data's bounds.
   */
  vtkSmartPointer<vtkPolyData> cut(vtkDataSet* data) const;
};
} // namespace parallax

#endif
