// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxTimeRange_h
#define pxTimeRange_h

#include "ParallaxExplorationModule.h"

#include <array>
#include <string>
#include <vector>

class vtkAlgorithm;

namespace parallax
{
struct ColorBy;

/**
 * The colour range "over time": the range of one array (component or magnitude, as ColorBy
 * says) over every time step a source advertises (TIME_STEPS in its output information, as
 * vtkPxPVDReader does for a .pvd collection). A source without time steps has one step, its
 * data as it is.
 */
struct PARALLAXEXPLORATION_EXPORT TimeRange
{
  /** The times visited (empty for a source without time steps). */
  std::vector<double> Times;
  /** The array's range at each time (one entry without time steps). */
  std::vector<std::array<double, 2>> PerStep;
  /** The union of PerStep. */
  std::array<double, 2> Range{ 0.0, 0.0 };

  /**
   * Update source at each of its time steps and take spec's array range there (with
   * spec.LogScale the smallest positive value is the lower end). where names the source in
   * errors. Throws parallax::Error (reader errors, the array missing at a step, no value).
   */
  static TimeRange of(vtkAlgorithm* source, const ColorBy& spec, const std::string& where);
  /**
   * The same for a file opened by ReaderRegistry::instance()'s reader for it. The result is
   * cached per file (and its modification time) and spec.
   */
  static TimeRange ofFile(const std::string& path, const ColorBy& spec);
};
} // namespace parallax

#endif
