// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxColorMap_h
#define pxColorMap_h

#include "ParallaxExplorationModule.h"

#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

class vtkLookupTable;

namespace parallax
{
/**
 * A colour map preset: a table of RGB colours in [0, 1] sampled evenly over [0, 1].
 *
 * - viridis, plasma, inferno, magma, cividis: the perceptually uniform maps of matplotlib
 *   (van der Walt and Smith; Nuñez et al. for cividis), its 256-entry tables.
 * - cool-warm: Moreland's diverging map (2009), blue (0.230, 0.299, 0.754) to red (0.706,
 *   0.016, 0.150) through the Msh colour space, as VTK's diverging colour transfer function.
 * - blue-red: the classic rainbow, hue 240 to 0 degrees in HSV (VTK's default table reversed).
 * - categorical: the ten Tableau colours (matplotlib's tab10), for class labels: each
 *   distinct value gets the next colour.
 * - grey: black to white (slices, window/level).
 */
class PARALLAXEXPLORATION_EXPORT ColorMap
{
public:
  std::string Name;
  bool Categorical = false;
  bool Diverging = false;
  std::vector<std::array<double, 3>> Colors;

  /** Names of all presets, in the order above. */
  static std::vector<std::string> names();
  /** The preset called name (case-insensitive); throws parallax::Error listing the known ones. */
  static const ColorMap& preset(const std::string& name);

  /** The colour at t in [0, 1] (clamped), linearly interpolated between table entries. */
  std::array<double, 3> at(double t) const;
  /**
   * A lookup table for values lo..hi: 256 colours (or the categorical ones), linear or log10
   * scale (log needs 0 < lo < hi). Values outside the range get the end colours.
   */
  vtkSmartPointer<vtkLookupTable> makeLookupTable(double lo,
    double hi,
    bool logScale = false) const;
};
} // namespace parallax

#endif
