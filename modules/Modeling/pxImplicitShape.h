// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxImplicitShape_h
#define pxImplicitShape_h

#include "ParallaxModelingModule.h"
#include "pxTransform.h" // for parallax::Vec3

#include <vtkSmartPointer.h>

#include <array>
#include <memory>
#include <string>

class vtkImageData;
class vtkPolyData;

namespace parallax
{
/**
 * A functional (implicit) solid: f(p) < 0 inside, f = 0 on the surface, f > 0 outside (VTK's
 * vtkImplicitFunction convention). Primitives are exact signed distance functions (sphere,
 * box with optional rounding, torus about z, capped cylinder along z, half-space); they
 * combine by min (union), max (intersection), max(a, -b) (difference) and the polynomial
 * smooth minimum of Quilez with blend radius k (smooth union, intersection, difference):
 * smin(a, b) = min(a, b) - k h^2 / 4 with h = max(k - |a - b|, 0) / k. Shapes are immutable
 * values that share their sub-trees.
 */
class PARALLAXMODELING_EXPORT ImplicitShape
{
public:
  enum class Kind
  {
    Sphere,
    Box,
    Torus,
    Cylinder,
    HalfSpace,
    Union,
    Intersection,
    Difference,
    SmoothUnion,
    SmoothIntersection,
    SmoothDifference
  };

  static ImplicitShape sphere(const Vec3& center, double radius);
  /** Axis-aligned box of half-extents halfSize, edges rounded by rounding (< min half size). */
  static ImplicitShape box(const Vec3& center, const Vec3& halfSize, double rounding = 0.0);
  /** Torus around the z axis through center: tube of radius minor at distance major. */
  static ImplicitShape torus(const Vec3& center, double major, double minor);
  /** Cylinder along z, capped, of the given radius and total height, centred at center. */
  static ImplicitShape cylinder(const Vec3& center, double radius, double height);
  /** The half-space n . p <= offset (n is normalised). Unbounded: give contour bounds. */
  static ImplicitShape halfSpace(const Vec3& normal, double offset);
  /** Union/Intersection/Difference (blend ignored) or the Smooth* kinds (blend > 0). */
  static ImplicitShape combine(Kind kind,
    const ImplicitShape& a,
    const ImplicitShape& b,
    double blend = 0.0);

  /**
   * Parse the JSON description (docs/user/modeling.md): leaves {"primitive": "sphere",
   * "center": [x,y,z], "radius": r}, "box" (center, size or half_size, rounding), "torus"
   * (center, major, minor), "cylinder" (center, radius, height), "half_space" (normal,
   * offset); nodes {"op": "union"|"intersection"|"difference"|"smooth_union"|
   * "smooth_intersection"|"smooth_difference", "blend": k, "children": [a, b]}. Throws
   * parallax::Error naming subject and the JSON path.
   */
  static ImplicitShape parse(const std::string& jsonText, const std::string& subject);

  Kind kind() const;
  double value(const Vec3& p) const;
  /** Central-difference gradient with step h. */
  Vec3 gradient(const Vec3& p, double h = 1e-6) const;
  /** A box that contains the inside {f < 0}; infinite entries for unbounded shapes. */
  std::array<double, 6> bounds() const;

private:
  struct Node;
  explicit ImplicitShape(std::shared_ptr<const Node> node);
  std::shared_ptr<const Node> Root;
};

/**
 * Sample f on a regular grid over bounds (xmin, xmax, ymin, ymax, zmin, zmax) with cubic
 * voxels, resolution cells along the longest side; the point scalars "f" are float.
 */
PARALLAXMODELING_EXPORT vtkSmartPointer<vtkImageData> sampleImplicitShape(
  const ImplicitShape& shape,
  const std::array<double, 6>& bounds,
  int resolution);

/**
 * The surface f = 0 by flying edges over the sampled grid: closed when the grid contains the
 * shape, outward triangles, unit normals from the analytic gradient ("Normals"). Without
 * bounds (nullptr) the shape's own bounds plus a margin of two cells are used; an unbounded
 * shape then throws parallax::Error.
 */
PARALLAXMODELING_EXPORT vtkSmartPointer<vtkPolyData> contourImplicitShape(
  const ImplicitShape& shape,
  int resolution,
  const std::array<double, 6>* bounds = nullptr);
} // namespace parallax

#endif
