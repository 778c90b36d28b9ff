// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxPolygonClipper_h
#define pxPolygonClipper_h

#include "ParallaxSoftwareRenderModule.h"

#include "pxClipVertex.h"

#include <cstdint>
#include <vector>

namespace parallax
{
/**
 * Stage 4: Sutherland-Hodgman polygon clipping (seed II.7) against the canonical view volume,
 * done in homogeneous clip space, before the division by w, so that nothing behind the eye
 * is ever divided: inside means -w <= x <= w, -w <= y <= w, -w <= z <= w.
 *
 * Each plane has a signed distance that is linear in the clip coordinates ("Skalarprodukt-
 * Test": the dot product of the vertex with the plane's 4-vector), >= 0 inside. The polygon
 * is clipped against the planes in the order Left, Right, Bottom, Top, Near, Far. Walking
 * the edges S -> P of the current polygon:
 *   S in,  P in  -> emit P
 *   S in,  P out -> emit I
 *   S out, P in  -> emit I, P
 *   S out, P out -> nothing
 * where I = In + t (Out - In), t = d_in / (d_in - d_out), interpolating all attributes.
 * Rules that make the result exact and crack-free:
 *   - a vertex ON a plane (d == 0) is inside and no intersection is made for an edge that
 *     merely touches the plane, so no duplicate corners appear;
 *   - I is always computed from the inside towards the outside vertex, so two triangles that
 *     share an edge get bit-identical intersection points (no cracks, no double pixels);
 *   - I is put exactly on its plane (x = w for Right, ...), so rounding never leaves a
 *     clipped corner a hair outside the volume. (Corners on a plane stay on it in the later
 *     passes: interpolating two such corners keeps x == w bit for bit.)
 */
class PARALLAXSOFTWARERENDER_EXPORT PolygonClipper
{
public:
  enum Plane
  {
    Left = 0,   // x >= -w
    Right = 1,  // x <=  w
    Bottom = 2, // y >= -w
    Top = 3,    // y <=  w
    Near = 4,   // z >= -w
    Far = 5     // z <=  w
  };

  /** Signed distance to a plane, >= 0 inside: w + x, w - x, w + y, w - y, w + z, w - z. */
  static double distance(const Vec4& clip, Plane plane);
  /** Bit (1 << plane) set for every plane the point is outside of. */
  static std::uint8_t outcode(const Vec4& clip);

  /** One Sutherland-Hodgman pass. */
  static std::vector<ClipVertex> clipAgainst(const std::vector<ClipVertex>& polygon, Plane plane);
  /** All six passes (planes that no vertex is outside of are skipped: no change). */
  static std::vector<ClipVertex> clip(const std::vector<ClipVertex>& polygon);

  /** Clip a segment (for wireframe); false if nothing is left. */
  static bool clipSegment(ClipVertex& a, ClipVertex& b);

  /**
   * User clipping planes (ClipPlane::inClipSpace): a homogeneous 4-vector q in clip
   * coordinates, inside where q . c >= 0. The same Sutherland-Hodgman pass as for the view
   * volume, with the plane's dot product as the signed distance (no snapping: the plane is
   * not an axis of clip space).
   */
  static double distance(const Vec4& clip, const Vec4& plane);
  static std::vector<ClipVertex> clipAgainst(const std::vector<ClipVertex>& polygon,
    const Vec4& plane);
  /** Liang-Barsky against the user planes only; false if nothing is left. */
  static bool clipSegment(ClipVertex& a, ClipVertex& b, const std::vector<Vec4>& planes);
};
} // namespace parallax

#endif
