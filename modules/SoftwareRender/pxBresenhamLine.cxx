// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxBresenhamLine.h"

#include <algorithm>
#include <cstdlib>

namespace parallax
{
std::vector<BresenhamLine::Pixel> BresenhamLine::pixels(int x0, int y0, int x1, int y1)
{
  const int steps = std::max(std::abs(x1 - x0), std::abs(y1 - y0));
  std::vector<Pixel> out(static_cast<std::size_t>(steps) + 1);
  walk(x0,
    y0,
    x1,
    y1,
    [&out](int x, int y, int step, int) {
      out[static_cast<std::size_t>(step)] = { x, y };
    });
  return out;
}
} // namespace parallax
