// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxProbe_h
#define pxProbe_h

#include "ParallaxExplorationModule.h"

#include <array>
#include <string>
#include <vector>

class vtkDataSet;

namespace parallax
{
/**
 * Values of a dataset's arrays at probe points, as vtkProbeFilter computes them: the value at
 * a grid point is the data there, between points the cell's interpolation (trilinear in a
 * voxel, linear in a simplex); cell arrays give the containing cell's value. Points outside
 * the data are marked invalid.
 */
struct PARALLAXEXPLORATION_EXPORT ProbeResult
{
  struct Column
  {
    std::string Name;
    int Components = 1;
  };
  struct Sample
  {
    std::array<double, 3> Position{ 0, 0, 0 };
    double Distance = 0.0; // along a line from its start
    bool Valid = false;
    /** Per column, its components. */
    std::vector<std::vector<double>> Values;
  };
  std::vector<Column> Columns;
  std::vector<Sample> Samples;

  static ProbeResult atPoint(vtkDataSet* data, const std::array<double, 3>& p);
  /** samples >= 2 points evenly from a to b, both ends included. Throws parallax::Error. */
  static ProbeResult alongLine(vtkDataSet* data,
    const std::array<double, 3>& a,
    const std::array<double, 3>& b,
    int samples);
  static ProbeResult atPoints(vtkDataSet* data, const std::vector<std::array<double, 3>>& points);

  /** The value of column name (component c) at sample i; throws parallax::Error if unknown. */
  double value(std::size_t sample, const std::string& name, int component = 0) const;
  /** CSV: distance,x,y,z,valid, then one column per component (NAME or NAME_0, NAME_1 ...). */
  std::string toCsv() const;
  /** JSON: {"samples": [{"position": [...], "distance": d, "valid": b, "values": {...}}]}. */
  std::string toJson() const;
};
} // namespace parallax

#endif
