// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxDirectivity_h
#define pxDirectivity_h

#include "ParallaxAcousticsModule.h"

#include "pxTransform.h"

#include <string>
#include <vector>

namespace parallax
{
/**
 * A first-order source directivity: the pressure gain towards a direction at angle theta from
 * the source's main axis is g(theta) = alpha + (1 - alpha) cos(theta), so g(0) = 1 and
 * g(180 deg) = 2 alpha - 1 (negative: the rear lobe has the opposite polarity). alpha = 1 is
 * omnidirectional, 0.7 sub-cardioid, 0.5 cardioid, 0.37 super-cardioid, 0.25 hyper-cardioid,
 * 0 figure of eight. The axis is a world direction (normalised on set).
 */
struct PARALLAXACOUSTICS_EXPORT Directivity
{
  double Alpha = 1.0;
  Vec3 Axis{ 0.0, 0.0, 1.0 };

  /** Gain towards a listener at `listener` from a source at `source`. */
  double gain(const Vec3& source, const Vec3& listener) const;
  /** Gain at angle thetaDeg off the axis. */
  double gainAt(double thetaDeg) const;
  bool omnidirectional() const { return this->Alpha == 1.0; }

  /**
   * A named pattern ("omni", "subcardioid", "cardioid", "supercardioid", "hypercardioid",
   * "figure8") along axis; throws parallax::Error for another name or a zero axis.
   */
  static Directivity pattern(const std::string& name, const Vec3& axis);
  /** alpha in [0, 1] along axis; throws parallax::Error otherwise. */
  static Directivity firstOrder(double alpha, const Vec3& axis);
  static std::vector<std::string> patternNames();
};
} // namespace parallax

#endif
