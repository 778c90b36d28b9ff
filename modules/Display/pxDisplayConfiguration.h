// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxDisplayConfiguration_h
#define pxDisplayConfiguration_h

#include "ParallaxDisplayModule.h"

#include "pxOffAxisProjection.h"

#include <string>
#include <vector>

namespace parallax
{
/**
 * A set of physical screens (a monitor, a workbench, a CAVE) with the viewer's defaults,
 * from the JSON files in data/displays (schema: docs/user/displays.md):
 * {"name", "ipd", "near", "far", "stereo"?, "description"?,
 *  "screens": [{"name", "lower_left", "lower_right", "upper_left", "pixels": [w, h]}]}.
 * Corners are metres in room (tracker) coordinates, y up.
 */
struct PARALLAXDISPLAY_EXPORT DisplayConfiguration
{
  std::string Name;
  std::string Description;
  double Ipd = 0.064;
  double Near = 0.05;
  double Far = 100.0;
  std::string Stereo = "mono";
  std::vector<Screen> Screens;

  /** Validates everything; errors name the file and the key path ("/screens/1/upper_left"). */
  static DisplayConfiguration load(const std::string& path);
  static DisplayConfiguration parse(const std::string& text, const std::string& source);
  /** A bundled configuration by name ("monitor", "workbench", "cave4", "cave5") or a path. */
  static DisplayConfiguration find(const std::string& nameOrPath);

  /**
   * The default world-to-room transform (navigation) that shows a scene with these bounds
   * (VTK order) in the middle of the display: its bounding sphere centred on the centroid of
   * the screens' centres, with a radius of 0.4 times the smallest screen side. Identity for
   * empty bounds.
   */
  Transform fitToDisplay(const double bounds[6]) const;
};
} // namespace parallax

#endif
