// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxNarrowPhase_h
#define pxNarrowPhase_h

#include "ParallaxCollisionModule.h"
#include "pxCollisionMesh.h"
#include "pxPose.h"

#include <array>
#include <chrono>
#include <cstddef>
#include <utility>
#include <vector>

namespace parallax
{
/**
 * What counts as a collision (the semantics of every query here):
 * - the meshes are closed point sets: triangles that only touch (a shared vertex, an edge on
 *   a face, coplanar faces) collide; a gap of one ulp does not;
 * - "exact" means exact predicates (CGAL Epick) on the doubles Pose::apply() returns;
 * - a closed mesh entirely inside another closed mesh is a collision of its own kind
 *   (containment) even though no triangles meet; open meshes cannot contain anything;
 * - degenerate triangles (see CollisionMesh) take no part.
 */
enum class ContactKind
{
  None,
  Surface,           // at least one pair of triangles meets
  FirstInsideSecond, // A is inside the closed B, surfaces apart
  SecondInsideFirst  // B is inside the closed A
};

PARALLAXCOLLISION_EXPORT const char* contactKindName(ContactKind kind);

struct NarrowPhaseOptions
{
  /** Stop at the first intersecting triangle pair (TrianglePairs then has one entry). */
  bool StopAtFirst = false;
  /** Compute contact segments of the intersecting pairs. */
  bool ComputeContacts = false;
  /** Test containment when no triangles meet (only for closed meshes). */
  bool CheckContainment = true;
};

/** A contact segment in world coordinates (P == Q for a contact point). */
struct ContactSegment
{
  std::array<double, 3> P{};
  std::array<double, 3> Q{};
};

struct MeshContact
{
  bool Collide = false;
  ContactKind Kind = ContactKind::None;
  /** (triangle of A, triangle of B), sorted, indices into the meshes' Triangles. */
  std::vector<std::pair<int, int>> TrianglePairs;
  std::vector<ContactSegment> Segments;
  std::size_t VolumeTests = 0;
  std::size_t TriangleTests = 0;
};

/** Exact collision of A at poseA with B at poseB (the semantics above). */
PARALLAXCOLLISION_EXPORT MeshContact collide(const CollisionMesh& a,
  const Pose& poseA,
  const CollisionMesh& b,
  const Pose& poseB,
  const NarrowPhaseOptions& options = {});

/** The answer of a bounding-volume query: approximate answers are "no" or "maybe". */
enum class Answer
{
  No,
  Maybe,
  Yes
};

PARALLAXCOLLISION_EXPORT const char* answerName(Answer answer);

/** When interruptible refinement must stop (any limit that is set). */
struct RefinementBudget
{
  /** Stop at this time point (time_point::max(): no deadline). */
  std::chrono::steady_clock::time_point Deadline = std::chrono::steady_clock::time_point::max();
  /** Stop after this many bounding-volume and triangle tests (0: no limit). */
  std::size_t MaxTests = 0;
  /** Refine at most this many hierarchy levels below the roots (-1: all). */
  int MaxLevel = -1;
};

struct InterruptibleResult
{
  Answer Result = Answer::No;
  /** Deepest level fully or partly refined. */
  int Level = 0;
  /** Node pairs still "maybe" when refinement stopped (0 unless Result is Maybe). */
  std::size_t OpenPairs = 0;
  std::size_t Tests = 0;
};

/**
 * Interruptible detection (seed VII.2.2): level 0 tests the bounding spheres of the roots,
 * every further level replaces each "maybe" node pair by its children's pairs (sphere, then
 * oriented box test) and tests triangle pairs exactly where both nodes are leaves. Returns
 * Yes at the first exact hit, No when no pair is left (after the containment test), and Maybe
 * when the budget ran out with pairs left; a Maybe counts as a collision. It never answers No
 * where collide() says the meshes collide.
 */
PARALLAXCOLLISION_EXPORT InterruptibleResult collideInterruptible(const CollisionMesh& a,
  const Pose& poseA,
  const CollisionMesh& b,
  const Pose& poseB,
  const RefinementBudget& budget);

/**
 * Swept test against tunnelling (seed VII.2.1): A moves by pure translation from poseA to
 * poseA + displacement (rotation fixed), B stays at poseB. Reports the triangle pairs that
 * meet at any time of the motion: each triangle of A sweeps the prism conv(T, T + d), tested
 * exactly against B's triangles; the hierarchy is traversed with the swept boxes. Containment
 * is not part of this test (use collide() at the end pose).
 */
PARALLAXCOLLISION_EXPORT MeshContact collideSwept(const CollisionMesh& a,
  const Pose& poseA,
  const std::array<double, 3>& displacement,
  const CollisionMesh& b,
  const Pose& poseB,
  bool stopAtFirst = false);
} // namespace parallax

#endif
