// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxStereoMode_h
#define pxStereoMode_h

#include "ParallaxRenderingModule.h"

#include <string>
#include <vector>

namespace parallax
{
/** How the two eye images reach the viewer (see docs/user/displays.md). */
enum class StereoMode
{
  Mono,               // the centre eye only
  Left,               // the left eye only
  Right,              // the right eye only
  AnaglyphRedCyan,    // colour anaglyph: left -> red, right -> green + blue
  AnaglyphRedGreen,   // the lecture's red-green glasses: grey levels, left red, right green
  SideBySide,         // each eye at full resolution, side by side (image twice as wide)
  SideBySideSqueezed, // each eye squeezed into half the width
  TopBottom,          // left on top, right below, each squeezed into half the height
  RowInterlaced,      // even rows (from the top) left, odd rows right
  ColumnInterlaced,   // even columns left, odd columns right
  Checkerboard,       // alternating pixels, left where row + column is even
  QuadBuffer          // left and right back buffers of a stereo visual
};

PARALLAXRENDERING_EXPORT const char* stereoModeName(StereoMode mode);
/** Accepts the names of stereoModeName(); false if unknown. */
PARALLAXRENDERING_EXPORT bool parseStereoMode(const std::string& text, StereoMode& out);
PARALLAXRENDERING_EXPORT std::vector<StereoMode> allStereoModes();
/** Output image size for a per-eye size (side-by-side doubles the width). */
PARALLAXRENDERING_EXPORT void stereoImageSize(StereoMode mode,
  int eyeWidth,
  int eyeHeight,
  int& imageWidth,
  int& imageHeight);
} // namespace parallax

#endif
