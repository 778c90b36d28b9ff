// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxPolygonRasterizer_h
#define pxPolygonRasterizer_h

#include "ParallaxSoftwareRenderModule.h"

#include "pxClipVertex.h"
#include "pxFrameBuffer.h"
#include "pxPerspectiveProjection.h"
#include "pxPhongReflection.h"
#include "pxScanConverter.h"
#include "pxSoftwareOptions.h"

#include <cstddef>
#include <vector>

namespace parallax
{
/**
 * Stages 5-7 for one clipped polygon: scan conversion (ScanConverter), the z-buffer test
 * (DepthBuffer) and shading, written into a FrameBuffer -- only on the rows that belong to
 * this rasterizer's part of the image partition, so that one rasterizer per thread can work
 * on the same target at once.
 *
 * Interpolation: every quantity is a plane over the window, f(x, y) = f0 + fx (x - x0) +
 * fy (y - y0), set up once per polygon from three of its corners and then evaluated at the
 * pixel centres along each span (start value plus k steps of fx: the seed's incremental
 * form). Depth is linear in the window. The other attributes are interpolated as a/w and 1/w
 * and divided per pixel (perspective-correct, as OpenGL does) unless PerspectiveCorrect is
 * false, when they are linear in the window -- which is what the seed's formulas for I_a,
 * I_b and I_s (III.2.2) are, and for a triangle exactly the same as interpolating down the
 * edges and then along the scanline.
 */
class PARALLAXSOFTWARERENDER_EXPORT PolygonRasterizer
{
public:
  /** Which rows a rasterizer writes: band b = y / BandRows belongs to part b mod Parts. */
  struct Rows
  {
    int Parts = 1;
    int Index = 0;
    int BandRows = 0; // 0: contiguous bands of height / Parts rows
    int Height = 0;
    /** >= 0 (with BandRows > 0): only band Band, rows [Band * BandRows, + BandRows). */
    int Band = -1;
    bool owns(int y) const;
    /** True if some row of [first, last] is owned. */
    bool ownsAny(int first, int last) const;
    /** The rows to scan: everything, or the contiguous band. */
    int begin() const;
    int end() const;
  };

  /** How a polygon is shaded. */
  struct Style
  {
    ShadingModel Shading = ShadingModel::Phong;
    const PhongReflection* Lighting = nullptr; // Gouraud, Phong, Hybrid
    PhongReflection::Coefficients K;
    Color3 FlatColor{ 1, 1, 1 }; // Flat: the polygon's (already lit) colour
    bool FlipNormals = false;    // a back face drawn with two-sided lighting
    double Opacity = 1.0;        // < 1: blended over what is there, depth not written
    bool PerspectiveCorrect = true;
    int Id = -1;
  };

  PolygonRasterizer(FrameBuffer& target, const Rows& rows);
  /** Write other rows from now on (the target's height is kept). */
  void setRows(const Rows& rows);

  /**
   * A convex polygon inside the view volume (after PolygonClipper) with its window points.
   * For Gouraud the vertices' Color is the lit colour, otherwise the base colour. Returns the
   * number of pixels written.
   */
  std::size_t drawPolygon(const std::vector<ClipVertex>& polygon,
    const std::vector<WindowPoint>& window,
    const Style& style);
  /** The same for n corners and their window points in arrays. */
  std::size_t drawPolygon(const ClipVertex* polygon,
    const WindowPoint* window,
    std::size_t n,
    const Style& style);

  /**
   * A clipped segment with Bresenham (BresenhamLine), colours (the vertices' Color) and depth
   * linear along it, endpoints in the pixels that contain them. depthBias: window depth by
   * which the line is moved towards the viewer for the depth test only.
   */
  std::size_t drawLine(const WindowPoint& a,
    const WindowPoint& b,
    const Color3& colorA,
    const Color3& colorB,
    double depthBias);

  /** A size x size square of pixels around the point. */
  std::size_t drawPoint(const WindowPoint& p, const Color3& color, int size, double depthBias);

private:
  bool writeLinePixel(int x, int y, double depth, const Color3& c, double depthBias);

  FrameBuffer& Target;
  Rows Part;
  ScanConverter Scan;
  std::vector<ScanConverter::Contour> Contours; // scratch
};
} // namespace parallax

#endif
