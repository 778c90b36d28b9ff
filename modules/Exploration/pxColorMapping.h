// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxColorMapping_h
#define pxColorMapping_h

#include "ParallaxExplorationModule.h"

#include <vtkSmartPointer.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

class vtkDataArray;
class vtkDataSet;
class vtkLookupTable;
class vtkMapper;
class vtkScalarBarActor;

namespace parallax
{
/**
 * "Colour this object by that array": which array (point or cell data), which component (or
 * the magnitude), the colour map, the range (from the data or custom) and the scale.
 */
struct PARALLAXEXPLORATION_EXPORT ColorBy
{
  enum class Association
  {
    Auto, // point data first, then cell data
    Point,
    Cell
  };
  std::string Array;
  Association Where = Association::Auto;
  /** -1: the magnitude (of several components; the value itself for one). */
  int Component = -1;
  std::string Map = "viridis";
  bool LogScale = false;
  /** Custom range; without one, the data's range (of the component or magnitude). */
  std::optional<std::array<double, 2>> Range;

  /**
   * Parse the CLI's "[point:|cell:]NAME[:COMPONENT]" (COMPONENT a number from 0, x/y/z, or
   * "magnitude"). Throws parallax::Error.
   */
  static ColorBy parse(const std::string& spec);
};

/** What applyColorBy did: the array found, the range used and the lookup table. */
struct PARALLAXEXPLORATION_EXPORT ColorMapping
{
  std::string Array;
  bool CellData = false;
  int Component = -1;
  int Components = 1;
  std::array<double, 2> Range{ 0.0, 1.0 };
  vtkSmartPointer<vtkLookupTable> Table;

  /** The array by spec (throws parallax::Error listing the arrays the data has). */
  static vtkDataArray* findArray(vtkDataSet* data, const ColorBy& spec, bool* cellData = nullptr);
  /**
   * The range of array's component (-1: magnitude); with positiveOnly the smallest value
   * above zero is the lower end (for log scales; throws when no value is positive).
   */
  static std::array<double, 2> dataRange(vtkDataArray* array, int component, bool positiveOnly);
  /** Build the mapping for data without a mapper (volumes and slices use Table). */
  static ColorMapping make(vtkDataSet* data, const ColorBy& spec);
  /**
   * Colour mapper's input by spec: scalar mode, array, component, lookup table and range.
   * Throws parallax::Error (unknown array or colour map, bad range).
   */
  static ColorMapping apply(vtkMapper* mapper, vtkDataSet* data, const ColorBy& spec);
  /** A scalar bar for the mapping, titled with the array name (and component). */
  vtkSmartPointer<vtkScalarBarActor> makeScalarBar() const;
  /** "Intensity", "Velocity[magnitude]", "Velocity[1]". */
  std::string title() const;
};
} // namespace parallax

#endif
