// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxScanConverter_h
#define pxScanConverter_h

#include "ParallaxSoftwareRenderModule.h"

#include <array>
#include <cstddef>
#include <functional>
#include <vector>

namespace parallax
{
/**
 * Stage 5 (solids): polygon fill by scanlines as in the seed (IV.1, IV.2). The polygon is
 * given as one or more closed contours in window coordinates (an outer boundary and any
 * holes, either orientation); the result is a list of horizontal spans.
 *
 * - Edge list: every non-horizontal edge goes into an edge table ordered by its first
 *   scanline; an active edge table holds the edges that cross the current scanline, kept
 *   sorted by x by insertion sort (the seed's "Insertsort", nearly sorted from one line to
 *   the next).
 * - DDA: an edge's x is advanced by m = dx/dy from one scanline to the next, starting where
 *   the edge enters its first scanline. An edge is always walked from that first scanline,
 *   also when only a band of rows is wanted, so its x values -- and the pixels -- are
 *   bit-identical whatever band (thread) asks for them.
 * - Even-odd rule: the sorted crossings are taken in pairs (x0, x1), (x2, x3), ... so concave
 *   polygons and polygons with holes fill correctly.
 * - Sampling and the tie rule: pixel (i, j) is filled when its centre (i + 0.5, j + 0.5) lies
 *   inside. A centre exactly on an edge counts as inside for a left or bottom edge and as
 *   outside for a right or top edge (scanline j uses the edges with y0 <= j + 0.5 < y1, a
 *   span covers centres in [x_left, x_right)). Two polygons that share an edge therefore
 *   never both write a pixel of it and never leave a gap between them (the seed's remark
 *   that shared edges are rendered twice does not apply).
 */
class PARALLAXSOFTWARERENDER_EXPORT ScanConverter
{
public:
  using Point = std::array<double, 2>;
  using Contour = std::vector<Point>;
  /** A run of pixels on row Y: X0 <= x < X1. */
  struct Span
  {
    int Y;
    int X0;
    int X1;
    bool operator==(const Span& o) const { return Y == o.Y && X0 == o.X0 && X1 == o.X1; }
  };
  using SpanFunction = std::function<void(int y, int x0, int x1)>;

  /** Spans are clipped to [0, width) x [0, height). */
  ScanConverter(int width, int height);

  /** Calls f for each span on the rows rowBegin <= y < rowEnd, bottom to top, left to right. */
  void convert(const std::vector<Contour>& contours,
    int rowBegin,
    int rowEnd,
    const SpanFunction& f);
  /** All spans of the window. */
  std::vector<Span> spans(const std::vector<Contour>& contours);
  /** How many pixels the polygon covers. */
  std::size_t pixelCount(const std::vector<Contour>& contours);

private:
  struct Edge
  {
    int YStart; // first scanline
    int YEnd;   // one past the last
    double X;   // x at the current scanline's centre
    double Slope;
  };
  int Width;
  int Height;
  std::vector<Edge> EdgeTable; // scratch, reused between polygons
  std::vector<Edge> Active;
};
} // namespace parallax

#endif
