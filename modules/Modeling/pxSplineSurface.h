// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxSplineSurface_h
#define pxSplineSurface_h

#include "ParallaxModelingModule.h"
#include "pxTransform.h" // for parallax::Vec3

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkPolyData;

namespace parallax
{
/**
 * One tensor-product patch over a control net of Rows x Columns points, stored row by row
 * (Points[r * Columns + c]). The first parameter u runs along the rows index r, the second v
 * along the columns index c; both range over [0, 1].
 *
 * - Bezier: degree (Rows - 1) x (Columns - 1), evaluated with de Casteljau's algorithm (a
 *   bicubic patch has a 4 x 4 net). The patch interpolates its four corner control points.
 * - BSpline: degree Degree in both directions (default 3, cubic) over Rows x Columns >=
 *   (Degree + 1)^2 control points, with uniform knots (the "floating" uniform B-spline:
 *   C^(Degree-1), does not reach the boundary control points) or clamped (open uniform)
 *   knots, which make the surface interpolate the corner control points. A clamped B-spline
 *   over a (Degree+1)^2 net is the Bezier patch of that net.
 */
struct PARALLAXMODELING_EXPORT SplinePatch
{
  enum class Kind
  {
    Bezier,
    BSpline
  };
  Kind Type = Kind::Bezier;
  int Rows = 4;
  int Columns = 4;
  std::vector<Vec3> Points;
  int Degree = 3;       ///< B-spline only
  bool Clamped = false; ///< B-spline only

  /** Throws parallax::Error (subject) when the net does not suit the type. */
  void validate(const std::string& subject) const;
  Vec3 point(double u, double v) const;
  /** Position and the partial derivatives dS/du, dS/dv at (u, v). */
  void evaluate(double u, double v, Vec3& position, Vec3& du, Vec3& dv) const;
  /** Unit normal du x dv; where that vanishes (a collapsed edge) it is taken just inside. */
  Vec3 normal(double u, double v) const;
};

/** The point of a Bezier curve of control points at t by de Casteljau's algorithm. */
PARALLAXMODELING_EXPORT Vec3 deCasteljau(std::vector<Vec3> points, double t);

/**
 * Tessellate patches at resolution x resolution quads each (two triangles per quad) into one
 * vtkPolyData: point data "Normals" (unit, from the derivatives, set as the normals) and
 * "TextureCoordinates" (u, v), cell data "PatchId". Points are not shared between patches.
 */
PARALLAXMODELING_EXPORT vtkSmartPointer<vtkPolyData> tessellatePatches(
  const std::vector<SplinePatch>& patches,
  int resolution);

/** The 32 bicubic Bezier patches of Newell's Utah teapot (public domain; see pxTeapot.cxx). */
PARALLAXMODELING_EXPORT std::vector<SplinePatch> utahTeapotPatches();

/**
 * Read patches from a file:
 * - `.bpt`: the classic Bezier patch text format: the number of patches, then per patch a
 *   line "n m" (the degrees) followed by (n+1)(m+1) lines "x y z";
 * - `.json`: {"patches": [{"type": "bezier"|"bspline", "rows": R, "columns": C,
 *   "degree": 3, "clamped": false, "points": [[x,y,z], ...]}, ...]} (see
 *   docs/user/modeling.md).
 * Throws parallax::Error naming the file and what is wrong.
 */
PARALLAXMODELING_EXPORT std::vector<SplinePatch> readSplinePatches(const std::string& path);
/** Parse the JSON form from text; subject names the source in errors. */
PARALLAXMODELING_EXPORT std::vector<SplinePatch> parseSplineJson(const std::string& text,
  const std::string& subject);
/** Write patches in the .bpt format (Bezier patches only; throws otherwise). */
PARALLAXMODELING_EXPORT std::string formatBpt(const std::vector<SplinePatch>& patches);
} // namespace parallax

#endif
