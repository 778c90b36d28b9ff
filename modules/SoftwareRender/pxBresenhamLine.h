// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxBresenhamLine_h
#define pxBresenhamLine_h

#include "ParallaxSoftwareRenderModule.h"

#include <array>
#include <vector>

namespace parallax
{
/**
 * Stage 5 (wireframe): Bresenham's line algorithm (1965; seed IV), integer only, all eight
 * octants: a gap-free sequence of pixels with exactly one pixel per step along the major
 * axis (|dx| >= |dy|: x is major; ties of |dx| == |dy| are diagonals).
 *
 * Tie rule: the line is always walked from the endpoint with the smaller major coordinate;
 * where the ideal line passes exactly midway between two pixels (the decision variable is
 * 0), the minor coordinate stays where it was, i.e. the pixel on that endpoint's side is
 * taken. The pixels are returned in order from (x0, y0) to (x1, y1), and a segment gives
 * the same pixels drawn in either direction (shared mesh edges draw identically).
 */
class PARALLAXSOFTWARERENDER_EXPORT BresenhamLine
{
public:
  using Pixel = std::array<int, 2>;
  static std::vector<Pixel> pixels(int x0, int y0, int x1, int y1);

  /**
   * The same walk without building a list: f(x, y, step, steps) for step = 0 .. steps,
   * steps = max(|dx|, |dy|), in the order from (x0, y0) to (x1, y1).
   */
  template<typename F>
  static void walk(int x0, int y0, int x1, int y1, F&& f);
};

template<typename F>
void BresenhamLine::walk(int x0, int y0, int x1, int y1, F&& f)
{
  const int adx = x1 > x0 ? x1 - x0 : x0 - x1;
  const int ady = y1 > y0 ? y1 - y0 : y0 - y1;
  const bool xMajor = adx >= ady;
  // Canonical direction: increasing major coordinate.
  const bool reversed = xMajor ? x0 > x1 : y0 > y1;
  int ax = reversed ? x1 : x0, ay = reversed ? y1 : y0;
  const int bx = reversed ? x0 : x1, by = reversed ? y0 : y1;
  const int steps = xMajor ? adx : ady;
  const int dMajor = steps, dMinor = xMajor ? ady : adx;
  const int sMinor = xMajor ? (by >= ay ? 1 : -1) : (bx >= ax ? 1 : -1);
  // err = 2 dMinor - dMajor decides whether the next pixel steps on the minor axis; err > 0
  // strictly, so an exact midpoint (err == 0) stays on the minor coordinate we came from.
  int err = 2 * dMinor - dMajor;
  for (int i = 0; i <= steps; ++i)
  {
    const int step = reversed ? steps - i : i;
    f(ax, ay, step, steps);
    if (err > 0)
    {
      if (xMajor)
      {
        ay += sMinor;
      }
      else
      {
        ax += sMinor;
      }
      err -= 2 * dMajor;
    }
    err += 2 * dMinor;
    if (xMajor)
    {
      ++ax;
    }
    else
    {
      ++ay;
    }
  }
}
} // namespace parallax

#endif
