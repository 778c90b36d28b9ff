// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxExplorationSection_h
#define pxExplorationSection_h

#include "ParallaxExplorationModule.h"

#include "pxExplorationView.h"
#include "pxImageSlice.h"
#include "pxVolumePresets.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace parallax
{
struct Node;

/**
 * A node's "exploration" section in the scene file: how the object is coloured,
 * volume-rendered and sliced. The GUI's Colour and Volume docks edit it (undoably, through
 * the document), the scene renderer shows it (installExplorationDecorator) in the app and in
 * `parallax render scene.parallax.json` alike. JSON (every key optional):
 *
 *   "exploration": { "color_by": "point:Elevation", "colormap": "viridis",
 *     "range": [0, 100], "log": false, "scalar_bar": true,
 *       ("range": "over_time": the range of color_by over every time step of a time-varying
 *        source, such as a .pvd collection; see TimeRange),
 *     "volume": true, "volume_preset": "mr",
 *     "transfer_function": { "colors": [[v, r, g, b], ...], "opacities": [[v, a], ...] },
 *       (with color_by and no volume, transfer_function is the surface's custom colour map:
 *        colours and per-value alpha from its points, values absolute, sampled over the range),
 *     "slices": [ { "axis": "z", "position": 40.5 },
 *                 { "origin": [x, y, z], "normal": [nx, ny, nz] } ],
 *     "window": 400, "level": 40 }
 */
struct PARALLAXEXPLORATION_EXPORT ExplorationSection
{
  static constexpr const char* Key = "exploration";

  std::string ColorBy;
  std::string ColorMap;
  std::optional<std::array<double, 2>> Range;
  /** The colour range is color_by's over all time steps (Range is then unused). */
  bool RangeOverTime = false;
  bool LogScale = false;
  bool ScalarBar = true;
  bool Volume = false;
  std::string VolumePreset;
  std::optional<TransferFunctionPreset> Transfer; // absolute values
  std::vector<SliceSpec> Slices;
  std::optional<std::array<double, 2>> WindowLevel; // window, level

  /** Nothing asked for (the section can be dropped). */
  bool empty() const;
  /** What the renderer applies (ExplorationView::apply). */
  ExplorationView view() const;

  std::string toJson() const;
  /** Parse a section; errors name where ("'head' exploration") and the key. */
  static ExplorationSection fromJson(const std::string& text, const std::string& where);
  /** The node's section, or an empty one. Throws parallax::Error for a malformed one. */
  static ExplorationSection of(const Node& node);
  bool operator==(const ExplorationSection& o) const;
};
} // namespace parallax

#endif
