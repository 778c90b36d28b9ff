// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxHeadPose_h
#define pxHeadPose_h

#include "ParallaxDisplayModule.h"

#include "pxTransform.h"

#include <string>

namespace parallax
{
enum class Eye
{
  Left,
  Right,
  Centre
};
PARALLAXDISPLAY_EXPORT const char* eyeName(Eye eye);
/** "left", "right", "centre" (or "center"); false if unknown. */
PARALLAXDISPLAY_EXPORT bool parseEye(const std::string& text, Eye& out);

/**
 * A tracked head in room coordinates (metres, y up). Without an orientation the head looks
 * along -z with +x to its right and +y up. Yaw turns about the room's +y, then pitch about
 * the head's (turned) +x, then roll about its view axis; all in degrees:
 * R = Ry(yaw) * Rx(pitch) * Rz(roll).
 */
struct PARALLAXDISPLAY_EXPORT HeadPose
{
  Vec3 Position{ 0.0, 0.0, 0.6 };
  double Yaw = 0.0;
  double Pitch = 0.0;
  double Roll = 0.0;

  Transform orientation() const;
  /** Eye position for an interpupillary distance ipd: head -/+ R (ipd/2, 0, 0). */
  Vec3 eye(Eye which, double ipd) const;

  /** "x,y,z" or "x,y,z,yaw,pitch,roll"; throws parallax::Error. */
  static HeadPose parse(const std::string& text);
};
} // namespace parallax

#endif
