// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxMeshInsideTest_h
#define pxMeshInsideTest_h

#include "ParallaxSpatialModule.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace parallax
{
/** A triangle soup: Points holds x,y,z per point, Triangles three point indices per triangle. */
struct PARALLAXSPATIAL_EXPORT TriangleMesh
{
  std::vector<double> Points;
  std::vector<std::int64_t> Triangles;

  std::size_t numberOfPoints() const { return this->Points.size() / 3; }
  std::size_t numberOfTriangles() const { return this->Triangles.size() / 3; }
};

/**
 * The same mesh with points of identical coordinates merged into one (OBJ files split
 * vertices at texture seams) and triangles that use a point twice dropped.
 */
PARALLAXSPATIAL_EXPORT TriangleMesh mergeCoincidentPoints(const TriangleMesh& mesh);

/**
 * "" when every edge of mesh (points merged) is shared by exactly two triangles, i.e. the
 * surface is closed and edge-manifold; otherwise why not, e.g. "the surface is not closed: 12
 * boundary edges (one from (0, 1, 2) to (0, 1, 3))".
 */
PARALLAXSPATIAL_EXPORT std::string closedSurfaceProblem(const TriangleMesh& mesh);

/**
 * Inside/outside of a closed triangle mesh with exact predicates: CGAL's
 * Side_of_triangle_mesh (an AABB tree and ray parity over Exact_predicates_inexact_constructions,
 * which detects degenerate rays and shoots again). The constructor throws parallax::Error when
 * the mesh is not closed or cannot be built as a 2-manifold (inconsistent orientation).
 */
class PARALLAXSPATIAL_EXPORT MeshInsideTest
{
public:
  enum class Side
  {
    Inside,
    Outside,
    Boundary
  };

  /** mesh must have merged points (mergeCoincidentPoints); subject names it in errors. */
  MeshInsideTest(const TriangleMesh& mesh, const std::string& subject);
  ~MeshInsideTest();
  MeshInsideTest(const MeshInsideTest&) = delete;
  MeshInsideTest& operator=(const MeshInsideTest&) = delete;

  Side side(const double point[3]) const;

private:
  struct Impl;
  std::unique_ptr<Impl> P;
};
} // namespace parallax

#endif
