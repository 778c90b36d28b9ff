// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxStereoMode.h"

namespace parallax
{
const char* stereoModeName(StereoMode mode)
{
  switch (mode)
  {
    case StereoMode::Mono:
      return "mono";
    case StereoMode::Left:
      return "left";
    case StereoMode::Right:
      return "right";
    case StereoMode::AnaglyphRedCyan:
      return "anaglyph";
    case StereoMode::AnaglyphRedGreen:
      return "red-green";
    case StereoMode::SideBySide:
      return "side-by-side";
    case StereoMode::SideBySideSqueezed:
      return "side-by-side-squeezed";
    case StereoMode::TopBottom:
      return "top-bottom";
    case StereoMode::RowInterlaced:
      return "row-interlaced";
    case StereoMode::ColumnInterlaced:
      return "column-interlaced";
    case StereoMode::Checkerboard:
      return "checkerboard";
    case StereoMode::QuadBuffer:
      return "quad-buffer";
  }
  return "mono";
}

std::vector<StereoMode> allStereoModes()
{
  return { StereoMode::Mono,
    StereoMode::Left,
    StereoMode::Right,
    StereoMode::AnaglyphRedCyan,
    StereoMode::AnaglyphRedGreen,
    StereoMode::SideBySide,
    StereoMode::SideBySideSqueezed,
    StereoMode::TopBottom,
    StereoMode::RowInterlaced,
    StereoMode::ColumnInterlaced,
    StereoMode::Checkerboard,
    StereoMode::QuadBuffer };
}

bool parseStereoMode(const std::string& text, StereoMode& out)
{
  for (StereoMode m : allStereoModes())
  {
    if (text == stereoModeName(m))
    {
      out = m;
      return true;
    }
  }
  if (text == "anaglyph-red-cyan" || text == "red-cyan")
  {
    out = StereoMode::AnaglyphRedCyan;
    return true;
  }
  return false;
}

void stereoImageSize(StereoMode mode, int eyeWidth, int eyeHeight, int& w, int& h)
{
  w = mode == StereoMode::SideBySide ? 2 * eyeWidth : eyeWidth;
  h = eyeHeight;
}
} // namespace parallax
