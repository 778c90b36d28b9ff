// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxMeshMeasures_h
#define pxMeshMeasures_h

#include "ParallaxModelingModule.h"

#include <vtkType.h>

class vtkPolyData;

namespace parallax
{
/**
 * Facts about a polygonal surface computed with plain VTK arithmetic (no CGAL), so that tests
 * can check CGAL's results independently. Points are merged by exact coordinates before the
 * edges are counted (files such as OBJ duplicate points along texture seams).
 */
struct PARALLAXMODELING_EXPORT MeshMeasures
{
  vtkIdType Points = 0;            ///< distinct point positions used by polygons
  vtkIdType Triangles = 0;         ///< triangles after fan-triangulating the polygons
  vtkIdType Edges = 0;             ///< distinct undirected edges
  vtkIdType BoundaryEdges = 0;     ///< edges with one incident triangle
  vtkIdType NonManifoldEdges = 0;  ///< edges with more than two incident triangles
  vtkIdType InconsistentEdges = 0; ///< edges whose two triangles traverse them the same way
  double Area = 0.0;
  /** Signed volume by the divergence theorem: positive for outward-facing triangles. */
  double Volume = 0.0;
  /** Closed 2-manifold: every edge has exactly two triangles, traversed in opposite ways. */
  bool closed() const
  {
    return this->Triangles > 0 && this->BoundaryEdges == 0 && this->NonManifoldEdges == 0 &&
           this->InconsistentEdges == 0;
  }
};

PARALLAXMODELING_EXPORT MeshMeasures measureMesh(vtkPolyData* mesh);
} // namespace parallax

#endif
