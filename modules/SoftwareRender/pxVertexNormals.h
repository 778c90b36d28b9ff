// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxVertexNormals_h
#define pxVertexNormals_h

#include "ParallaxSoftwareRenderModule.h"

#include <vtkSmartPointer.h>

#include <string>

class vtkPolyData;

namespace parallax
{
class FilterRegistry;

/**
 * Vertex normals as the average of the adjacent face normals (seed III.2.2, step 1), on the
 * mesh's topology in OpenMesh (a polygon mesh with half-edges; the circulators give the faces
 * around a vertex in order):
 *
 *   N_v = normalize( sum over faces f at v of w_f N_f ),  N_f the unit face normal
 *
 * with w_f = 1 (Unweighted; vtkPolyDataNormals' rule), the face's area (Area) or its interior
 * angle at v (Angle, Thuermer and Wuethrich; independent of how a face is triangulated).
 * Feature angle: an edge whose two faces' normals differ by more than it (and a boundary edge)
 * cuts the ring of faces around a vertex; each run of faces between cuts gets its own copy of
 * the vertex with its own normal (a cube keeps sharp corners, as vtkPolyDataNormals'
 * splitting). 180 degrees: no splitting.
 *
 * Polygons of any size are used as they are (strips are split into triangles first); lines and
 * vertices are dropped. Point data is copied to the split copies. Polygons OpenMesh cannot hold
 * (non-manifold corners or edges, repeated corners) get their own copies of their corners, so
 * their normals are their face normals. Degenerate polygons (zero area) add nothing.
 */
class PARALLAXSOFTWARERENDER_EXPORT VertexNormals
{
public:
  enum class Weighting
  {
    Unweighted,
    Area,
    Angle
  };

  Weighting Weights = Weighting::Angle;
  /** Degrees in [0, 180]. */
  double FeatureAngle = 30.0;

  /** The surface with the "Normals" point array (a new polydata; input is not changed). */
  vtkSmartPointer<vtkPolyData> compute(vtkPolyData* input) const;
  /** Points that were split into more than one copy in the last compute(). */
  std::size_t splitVertices() const { return this->Split; }

  /** "unweighted", "area", "angle"; false for anything else. */
  static bool parseWeighting(const std::string& text, Weighting& out);
  static const char* weightingName(Weighting w);

  /**
   * Add "vertex-normals" (properties weighting, feature_angle) to registry, so it is in the
   * GUI's Filters menu, scene files and `parallax apply`. Called from the CLI's and the GUI's
   * start-up.
   */
  static void registerFilter(FilterRegistry& registry);

private:
  mutable std::size_t Split = 0;
};
} // namespace parallax

#endif
