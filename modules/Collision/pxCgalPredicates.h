// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxCgalPredicates_h
#define pxCgalPredicates_h

// Private header of Parallax::Collision: the exact geometry, implemented with CGAL (Epick:
// exact predicates, inexact constructions) in pxCgalPredicates.cxx. Plain doubles only.

#include <array>
#include <memory>
#include <vector>

namespace parallax
{
namespace cgal
{
/** Exact: are p, q, r collinear (or coincident)? Such a triangle violates CGAL's preconditions. */
bool collinear(const double* p, const double* q, const double* r);

/**
 * Exact: do the closed triangles (a0, a1, a2) and (b0, b1, b2) share a point? A degenerate
 * triangle (collinear corners) is tested as the segment between its extreme corners, or as a
 * point, so CGAL's non-degeneracy preconditions always hold.
 */
bool trianglesIntersect(const double* a0,
  const double* a1,
  const double* a2,
  const double* b0,
  const double* b1,
  const double* b2);

/** The intersection of two non-degenerate triangles as segments (a point is a segment P = Q;
 * a coplanar overlap gives the boundary edges of the overlap polygon). */
void triangleContact(const double* a0,
  const double* a1,
  const double* a2,
  const double* b0,
  const double* b1,
  const double* b2,
  std::vector<std::array<double, 6>>& segments);

/**
 * Exact on the given doubles: does the triangle (b0, b1, b2) meet the volume swept by the
 * triangle (a0, a1, a2) translated by s * d for s in [0, 1] (the prism conv(A, A + d))?
 */
bool sweptTriangleIntersects(const double* a0,
  const double* a1,
  const double* a2,
  const double* d,
  const double* b0,
  const double* b1,
  const double* b2);

/**
 * Closedness by CGAL: merge identical points, orient the soup, build a Surface_mesh; true when
 * that succeeds and the mesh has no border (a closed, orientable 2-manifold).
 */
bool isClosedMesh(const std::vector<std::array<double, 3>>& points,
  const std::vector<std::array<int, 3>>& tris);

/** Side_of_triangle_mesh over a closed mesh (isClosedMesh must be true). */
class InsideOracle
{
public:
  InsideOracle(const std::vector<std::array<double, 3>>& points,
    const std::vector<std::array<int, 3>>& tris);
  ~InsideOracle();
  InsideOracle(const InsideOracle&) = delete;
  InsideOracle& operator=(const InsideOracle&) = delete;
  /** Exact: is p strictly inside, or on the surface (boundary counts as inside)? */
  bool contains(const double* p) const;

private:
  struct Internal;
  std::unique_ptr<Internal> Impl;
};
} // namespace cgal
} // namespace parallax

#endif
