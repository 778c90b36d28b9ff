// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxTimeOfImpact_h
#define pxTimeOfImpact_h

#include "ParallaxCollisionModule.h"
#include "pxCollisionMesh.h"
#include "pxRigidMotion.h"

#include <array>
#include <chrono>
#include <cstddef>

namespace parallax
{
struct TimeOfImpactOptions
{
  /** Contact when the surfaces come this close; <= 0: 1e-6 x the larger bounding radius. */
  double Tolerance = 0.0;
  /** Advancement steps before giving up; the answer is then a (conservative) hit. */
  int MaxIterations = 100;
  /**
   * Interruptible (time-critical mode): once this time has passed, the test stops after its
   * current distance query and reports Interrupted with S the safe time reached so far.
   */
  std::chrono::steady_clock::time_point Deadline = std::chrono::steady_clock::time_point::max();
};

struct TimeOfImpact
{
  /** The surfaces come within Tolerance during the motion (or the iterations ran out). */
  bool Hit = false;
  /** The first s in [0, 1] found with distance <= Tolerance; 1 without a hit. */
  double S = 1.0;
  /** Surface distance at S, the closest points there and the unit normal from A to B. */
  double Distance = 0.0;
  std::array<double, 3> PointA{};
  std::array<double, 3> PointB{};
  std::array<double, 3> Normal{ 0, 0, 0 };
  /**
   * The contact point for a response (with a hit): the mean of the vertices of the smaller of
   * the two contact features, where a feature is a mesh's vertices within a small distance of
   * its extreme along the normal (A's along +Normal, B's along -Normal): the face centre for a
   * face on a face, an edge's middle, a vertex.
   */
  std::array<double, 3> Point{ 0, 0, 0 };
  int Iterations = 0;
  bool Converged = true; // false: MaxIterations reached (Hit is then set, conservatively)
  /**
   * The deadline stopped the test: no contact over [0, S] (the surfaces are more than the
   * tolerance apart at S and cannot have touched before), the rest of the motion untested
   * (Hit false: the caller counts the pair as "maybe").
   */
  bool Interrupted = false;
  std::size_t TriangleTests = 0;
};

/**
 * Swept test for translation and rotation by conservative advancement (Mirtich 1996): with
 * distance d at s and mu bounding how fast any point of A can approach any point of B
 * (|dA - dB| + angleA rA + angleB rB, r the largest distance of a vertex from the motion's
 * centre), no contact can happen before s + d / mu, so s advances by that much until the
 * distance falls to the tolerance or s passes 1. The first contact is therefore never skipped
 * (no tunnelling, however fast or thin): S is at most the true time of first contact and the
 * distance at S at most Tolerance. Meshes that start closer than Tolerance but apart (where an
 * earlier contact left them) count as in contact only once they come within half their
 * initial distance, so they can move apart. Containment is not part of this test.
 */
PARALLAXCOLLISION_EXPORT TimeOfImpact timeOfImpact(const CollisionMesh& a,
  const RigidMotion& motionA,
  const CollisionMesh& b,
  const RigidMotion& motionB,
  const TimeOfImpactOptions& options = {});
} // namespace parallax

#endif
