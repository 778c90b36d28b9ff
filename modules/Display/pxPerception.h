// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxPerception_h
#define pxPerception_h

#include "ParallaxDisplayModule.h"

#include "pxOffAxisProjection.h"

#include <vector>

namespace parallax
{
/**
 * Where a viewer perceives a stereo image that was computed for another eye position (the
 * lecture's appendix: rigid stereograms make objects move with the eyes). A virtual point P
 * is drawn on the screen where the rays from the assumed eyes through P meet the screen
 * plane; the viewer's true eyes see those two image points, and the point is perceived where
 * the two viewing rays come closest (their midpoint; Gap is their distance, non-zero when the
 * eyes are offset vertically).
 */
class PARALLAXDISPLAY_EXPORT Perception
{
public:
  struct Result
  {
    bool Valid = false;
    Vec3 Perceived{ 0, 0, 0 };
    double Gap = 0.0;
  };

  /** Perceived position of P (room coordinates). */
  static Result perceive(const Screen& screen,
    const Vec3& assumedLeft,
    const Vec3& assumedRight,
    const Vec3& trueLeft,
    const Vec3& trueRight,
    const Vec3& point);

  struct Sample
  {
    double Distance;   // of the intended point from the screen, + towards the viewer
    Vec3 Intended;     // room coordinates
    Vec3 Perceived;    // room coordinates
    double DeviationX; // perceived - intended along the screen's right axis
    double DeviationY; // ... along its up axis
    double DeviationZ; // ... along its normal (depth)
    double Gap;
  };

  /**
   * Samples on the line through the screen centre along its normal, from `behind` metres
   * behind the screen to `front` metres in front of it.
   */
  static std::vector<Sample> curve(const Screen& screen,
    const Vec3& assumedLeft,
    const Vec3& assumedRight,
    const Vec3& trueLeft,
    const Vec3& trueRight,
    double behind,
    double front,
    int count);
};
} // namespace parallax

#endif
