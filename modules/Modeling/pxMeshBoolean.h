// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxMeshBoolean_h
#define pxMeshBoolean_h

#include "ParallaxModelingModule.h"

#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <string>
#include <vector>

class vtkPolyData;

namespace parallax
{
/** The three CSG operations on solids bounded by closed meshes. */
enum class BooleanOperation
{
  Union,
  Intersection,
  Difference ///< first minus second
};

/** "union", "intersection", "difference" (also "minus"); throws parallax::Error otherwise. */
PARALLAXMODELING_EXPORT BooleanOperation parseBooleanOperation(const std::string& name);
PARALLAXMODELING_EXPORT const char* booleanOperationName(BooleanOperation operation);

/** What checkSolid found out about one input mesh (after merging points, triangulating). */
struct PARALLAXMODELING_EXPORT SolidCheck
{
  vtkIdType Triangles = 0;
  vtkIdType BoundaryEdges = 0;
  bool Closed = false;
  bool SelfIntersectionsChecked = false;
  bool SelfIntersecting = false;
  /** Pairs of triangles that intersect in more than a shared vertex or edge (when checked). */
  vtkIdType IntersectingPairs = 0;
  double Volume = 0.0; ///< signed; negative for an inward-facing mesh
};

struct PARALLAXMODELING_EXPORT BooleanOptions
{
  /**
   * Test each input for self-intersections over the whole mesh before the operation (CGAL's
   * does_self_intersect). When off, only the triangles near the intersection curve are checked
   * (the corefinement's own test), which is faster but misses self-intersections elsewhere.
   */
  bool CheckSelfIntersections = true;
  /**
   * Compute the intersection points exactly (CGAL's Epeck kernel, default) and round them to
   * doubles at the end. Off: double-precision constructions (Epick), faster, but nearly
   * degenerate inputs (coplanar faces, vertices on the other surface) can then give
   * self-intersecting or degenerate output.
   */
  bool ExactConstructions = true;
  /** Test the result for self-intersections too (reported in BooleanResult). */
  bool CheckResult = false;
  /**
   * Keep converted and validated inputs in a small process-wide cache keyed by their content
   * (points and polygons compared byte for byte), so an input seen before (a CSG tree's
   * repeated leaf, the GUI re-running an operation) skips conversion and checks. Default on;
   * clearBooleanInputCache() empties it.
   */
  bool CacheInputs = true;
  /**
   * Use CGAL's generic routines instead of the direct ones: Surface_mesh::add_face to build
   * the meshes, does_self_intersect / self_intersections for the whole-mesh test, add_face
   * copies between the kernels, and the corefinement's own local test as well. The same
   * answers, slower; for tests (exactness of the direct paths) and benchmarks.
   */
  bool ReferenceImplementation = false;
  /** Prepare (convert, check) the second input on a second thread. Off: all on the caller's. */
  bool Parallel = true;
};

/** One step of a boolean operation and the CPU time its thread spent in it. */
struct PARALLAXMODELING_EXPORT BooleanStage
{
  std::string Name;
  int Thread = 0; ///< 0: the calling thread; 1: the thread that prepares the second input
  double CpuSeconds = 0.0;
};

struct PARALLAXMODELING_EXPORT BooleanResult
{
  vtkSmartPointer<vtkPolyData> Mesh;
  vtkIdType Triangles = 0;
  double Volume = 0.0;
  bool Closed = false;
  bool ResultChecked = false;
  bool SelfIntersecting = false;
  /** Zero-area triangles removed from the inputs before the operation. */
  vtkIdType RepairedInputTriangles = 0;
  /**
   * Zero-area triangles removed from the result after rounding its exact points to doubles
   * (edges shorter than the rounding, where the inputs nearly touch).
   */
  vtkIdType RepairedResultTriangles = 0;
  /** Inputs (0, 1 or 2) taken from the cache of validated inputs. */
  int CachedInputs = 0;
  /**
   * CPU seconds (of the threads that did the work, summed): conversion of the inputs to CGAL
   * meshes, the cache and the copies to the exact kernel (ConvertSeconds); the checks of the
   * inputs with the whole-mesh self-intersection tests (CheckSeconds); the corefinement; the
   * rounding, the checks of the result, the conversion to VTK and freeing the CGAL meshes
   * (OutputSeconds). Stages lists every step with its thread.
   */
  double ConvertSeconds = 0.0;
  double CheckSeconds = 0.0;
  double CorefineSeconds = 0.0;
  double OutputSeconds = 0.0;
  std::vector<BooleanStage> Stages;
};

/**
 * Checks one mesh the way booleanOperation does and returns the facts without throwing for
 * a bad mesh (it throws parallax::Error only for an empty mesh or non-manifold connectivity).
 * referenceImplementation: CGAL's generic routines (BooleanOptions::ReferenceImplementation).
 */
PARALLAXMODELING_EXPORT SolidCheck checkSolid(vtkPolyData* mesh,
  const std::string& name,
  bool checkSelfIntersections = true,
  bool referenceImplementation = false);

/**
 * first OP second with CGAL's corefinement (Polygon_mesh_processing, exact predicates).
 * Inputs: triangles or polygons (triangulated), points merged by exact position; each must be
 * closed, manifold and free of self-intersections, or parallax::Error names the input
 * (nameFirst/nameSecond) and the problem. Zero-area triangles are removed first (CGAL's
 * remove_degenerate_faces; counted in the result). An inward-facing
 * input (negative volume) is reoriented. The result is a closed triangle mesh with outward
 * normals (possibly empty, e.g. the intersection of disjoint solids).
 */
/** Empty the cache of validated inputs (BooleanOptions::CacheInputs). */
PARALLAXMODELING_EXPORT void clearBooleanInputCache();

PARALLAXMODELING_EXPORT BooleanResult booleanOperation(vtkPolyData* first,
  vtkPolyData* second,
  BooleanOperation operation,
  const BooleanOptions& options = BooleanOptions(),
  const std::string& nameFirst = "first mesh",
  const std::string& nameSecond = "second mesh");
} // namespace parallax

#endif
