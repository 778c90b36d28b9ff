// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 5 (wireframe): Bresenham's line in all eight octants, worked by hand.
#include "pxBresenhamLine.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace parallax;
using Pixels = std::vector<BresenhamLine::Pixel>;

TEST(BresenhamLine, AllEightOctantsFromTheOrigin)
{
  // Slope 2/5: the ideal y at x = 0..5 is 0, 0.4, 0.8, 1.2, 1.6, 2 -> 0, 0, 1, 1, 2, 2 (no
  // ties), and the other octants are its mirror images, listed from (0, 0) to the end.
  EXPECT_EQ(BresenhamLine::pixels(0, 0, 5, 2),
    (Pixels{ { 0, 0 }, { 1, 0 }, { 2, 1 }, { 3, 1 }, { 4, 2 }, { 5, 2 } })); // octant 1
  EXPECT_EQ(BresenhamLine::pixels(0, 0, 2, 5),
    (Pixels{ { 0, 0 }, { 0, 1 }, { 1, 2 }, { 1, 3 }, { 2, 4 }, { 2, 5 } })); // octant 2
  EXPECT_EQ(BresenhamLine::pixels(0, 0, -2, 5),
    (Pixels{ { 0, 0 }, { 0, 1 }, { -1, 2 }, { -1, 3 }, { -2, 4 }, { -2, 5 } })); // octant 3
  EXPECT_EQ(BresenhamLine::pixels(0, 0, -5, 2),
    (Pixels{ { 0, 0 }, { -1, 0 }, { -2, 1 }, { -3, 1 }, { -4, 2 }, { -5, 2 } })); // octant 4
  EXPECT_EQ(BresenhamLine::pixels(0, 0, -5, -2),
    (Pixels{ { 0, 0 }, { -1, 0 }, { -2, -1 }, { -3, -1 }, { -4, -2 }, { -5, -2 } })); // 5
  EXPECT_EQ(BresenhamLine::pixels(0, 0, -2, -5),
    (Pixels{ { 0, 0 }, { 0, -1 }, { -1, -2 }, { -1, -3 }, { -2, -4 }, { -2, -5 } })); // 6
  EXPECT_EQ(BresenhamLine::pixels(0, 0, 2, -5),
    (Pixels{ { 0, 0 }, { 0, -1 }, { 1, -2 }, { 1, -3 }, { 2, -4 }, { 2, -5 } })); // octant 7
  EXPECT_EQ(BresenhamLine::pixels(0, 0, 5, -2),
    (Pixels{ { 0, 0 }, { 1, 0 }, { 2, -1 }, { 3, -1 }, { 4, -2 }, { 5, -2 } })); // octant 8
}

TEST(BresenhamLine, AxesDiagonalsAndSinglePixels)
{
  EXPECT_EQ(BresenhamLine::pixels(2, 3, 5, 3), (Pixels{ { 2, 3 }, { 3, 3 }, { 4, 3 }, { 5, 3 } }));
  EXPECT_EQ(BresenhamLine::pixels(2, 3, 2, 0), (Pixels{ { 2, 3 }, { 2, 2 }, { 2, 1 }, { 2, 0 } }));
  EXPECT_EQ(
    BresenhamLine::pixels(0, 0, -3, 3), (Pixels{ { 0, 0 }, { -1, 1 }, { -2, 2 }, { -3, 3 } }));
  EXPECT_EQ(BresenhamLine::pixels(7, 7, 7, 7), (Pixels{ { 7, 7 } }));
}

TEST(BresenhamLine, TiesStayOnTheSideOfTheSmallerMajorCoordinate)
{
  // Slope 1/2: at x = 1 and x = 3 the ideal line is exactly midway between two pixels.
  const Pixels up{ { 0, 0 }, { 1, 0 }, { 2, 1 }, { 3, 1 }, { 4, 2 } };
  EXPECT_EQ(BresenhamLine::pixels(0, 0, 4, 2), up);
  // Drawn the other way round: the same pixels, in the reverse order.
  EXPECT_EQ(BresenhamLine::pixels(4, 2, 0, 0), Pixels(up.rbegin(), up.rend()));
  EXPECT_EQ(BresenhamLine::pixels(0, 0, 4, -2),
    (Pixels{ { 0, 0 }, { 1, 0 }, { 2, -1 }, { 3, -1 }, { 4, -2 } }));
  // Going left, the walk starts at x = -4, so the ties keep that end's rows.
  EXPECT_EQ(BresenhamLine::pixels(0, 0, -4, 2),
    (Pixels{ { 0, 0 }, { -1, 1 }, { -2, 1 }, { -3, 2 }, { -4, 2 } }));
}

TEST(BresenhamLine, GapFreeAndWithinHalfAPixelOfTheIdealLine)
{
  for (int x1 = -9; x1 <= 9; ++x1)
  {
    for (int y1 = -9; y1 <= 9; ++y1)
    {
      const Pixels p = BresenhamLine::pixels(0, 0, x1, y1);
      ASSERT_EQ(p.size(), std::size_t(std::max(std::abs(x1), std::abs(y1))) + 1);
      EXPECT_EQ(p.front(), (BresenhamLine::Pixel{ 0, 0 }));
      EXPECT_EQ(p.back(), (BresenhamLine::Pixel{ x1, y1 }));
      for (std::size_t i = 0; i < p.size(); ++i)
      {
        if (i > 0)
        {
          EXPECT_LE(std::abs(p[i][0] - p[i - 1][0]), 1);
          EXPECT_LE(std::abs(p[i][1] - p[i - 1][1]), 1);
        }
        // Distance along the minor axis from the ideal line <= 1/2.
        if (std::abs(x1) >= std::abs(y1) && x1 != 0)
        {
          EXPECT_LE(std::abs(p[i][1] - double(y1) * p[i][0] / x1), 0.5 + 1e-12);
        }
        else if (y1 != 0)
        {
          EXPECT_LE(std::abs(p[i][0] - double(x1) * p[i][1] / y1), 0.5 + 1e-12);
        }
      }
    }
  }
}
