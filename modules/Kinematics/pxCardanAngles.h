// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxCardanAngles_h
#define pxCardanAngles_h

#include "ParallaxKinematicsModule.h"

#include <array>
#include <string>

namespace parallax
{
/**
 * A Cardan (Tait-Bryan) sequence of three different axes, written as in scipy's Rotation:
 * upper case = intrinsic (rotating axes), "XYZ": R = R_X(a1) R_Y(a2) R_Z(a3), the usual
 * joint-angle convention (first angle about the proximal segment's axis); lower case =
 * extrinsic (fixed axes), "xyz": R = R_z(a3) R_y(a2) R_x(a1). Angles are returned in the order
 * of the letters. Rotations are right-handed; R maps rotated (distal) coordinates into the
 * reference (proximal) frame.
 */
struct PARALLAXKINEMATICS_EXPORT CardanSequence
{
  std::array<int, 3> Axes{ 0, 1, 2 };
  bool Intrinsic = true;

  /** "XYZ", "ZXY", "xyz", ...; throws parallax::Error for anything else. */
  static CardanSequence parse(const std::string& text);
  std::string name() const;
};

/** Row-major 3x3 rotation. */
using Rotation3 = std::array<double, 9>;

/**
 * The three angles (degrees) of R in the sequence. The middle angle is in [-90, 90], the
 * others in (-180, 180]. At gimbal lock (cos of the middle angle below 1e-9) only
 * the sum or difference of the outer angles is defined: the third angle is set to 0.
 */
PARALLAXKINEMATICS_EXPORT std::array<double, 3> cardanAngles(const Rotation3& r,
  const CardanSequence& sequence);
/** The rotation for three angles (degrees) in the sequence. */
PARALLAXKINEMATICS_EXPORT Rotation3 cardanRotation(const std::array<double, 3>& degrees,
  const CardanSequence& sequence);
/** The joint rotation R_proximal^T R_distal (distal frame expressed in the proximal frame). */
PARALLAXKINEMATICS_EXPORT Rotation3 relativeRotation(const Rotation3& proximal,
  const Rotation3& distal);
} // namespace parallax

#endif
