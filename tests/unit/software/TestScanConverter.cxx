// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 5: scanline polygon fill with an edge list, DDA and the even-odd rule (seed IV.2).
#include "pxScanConverter.h"

#include <gtest/gtest.h>

#include <random>

using namespace parallax;
using Contour = ScanConverter::Contour;

namespace
{
/** Brute force: is (px, py) inside by the even-odd crossing rule with the same half-open
 * convention (an edge counts for y0 <= py < y1; a crossing at x counts when x <= px)? */
bool inside(const std::vector<Contour>& contours, double px, double py)
{
  bool in = false;
  for (const Contour& c : contours)
  {
    for (std::size_t i = 0; i < c.size(); ++i)
    {
      const auto& a = c[i];
      const auto& b = c[(i + 1) % c.size()];
      const auto& lo = a[1] < b[1] ? a : b;
      const auto& hi = a[1] < b[1] ? b : a;
      if (lo[1] <= py && py < hi[1])
      {
        const double x = lo[0] + (py - lo[1]) * (hi[0] - lo[0]) / (hi[1] - lo[1]);
        if (x <= px)
        {
          in = !in;
        }
      }
    }
  }
  return in;
}
} // namespace

TEST(ScanConverter, ConcavePolygonWithAHoleHasTheHandCountedPixels)
{
  // A chevron: the 20 x 20 square with a V notch from the top corners down to (10, 10),
  // and a 4 x 4 square hole. Rows 0-9 are full: 10 x 20 = 200. Rows j = 10 + k (k = 0..9,
  // centre y = 10.5 + k) hold [0, 9.5 - k) and [10.5 + k, 20): the notch edges pass exactly
  // through pixel centres, which count for the right span's left edge but not for the left
  // span's right edge, so 9 - k + 10 - k = 19 - 2k pixels, 100 in all (the notch's area is
  // exactly 100). The hole removes 16. Total 284 = the area.
  const Contour outer = { { 0, 0 }, { 20, 0 }, { 20, 20 }, { 10, 10 }, { 0, 20 } };
  const Contour hole = { { 4, 2 }, { 8, 2 }, { 8, 6 }, { 4, 6 } };
  ScanConverter sc(64, 64);
  EXPECT_EQ(sc.pixelCount({ outer, hole }), 284u);
  EXPECT_EQ(sc.pixelCount({ outer }), 300u);
  // The hole's orientation does not matter under the even-odd rule.
  const Contour reversedHole(hole.rbegin(), hole.rend());
  EXPECT_EQ(sc.pixelCount({ outer, reversedHole }), 284u);

  const auto spans = sc.spans({ outer, hole });
  // Row 3 crosses the hole: [0, 4) and [8, 20).
  std::vector<ScanConverter::Span> row3, row12;
  for (const auto& s : spans)
  {
    if (s.Y == 3)
    {
      row3.push_back(s);
    }
    if (s.Y == 12)
    {
      row12.push_back(s);
    }
  }
  EXPECT_EQ(row3, (std::vector<ScanConverter::Span>{ { 3, 0, 4 }, { 3, 8, 20 } }));
  // Row 12 (k = 2): [0, 7) and [12, 20).
  EXPECT_EQ(row12, (std::vector<ScanConverter::Span>{ { 12, 0, 7 }, { 12, 12, 20 } }));
}

TEST(ScanConverter, TwoTrianglesSharingAnEdgeCoverEachPixelOnce)
{
  // A 10 x 10 square split along a diagonal that passes through no pixel centre exactly and
  // one that does: every pixel exactly once, no gaps, no doubles.
  for (const double s : { 0.0, 0.3 })
  {
    const Contour a = { { 0 + s, 0 }, { 10 + s, 0 }, { 10 + s, 10 } };
    const Contour b = { { 0 + s, 0 }, { 10 + s, 10 }, { 0 + s, 10 } };
    ScanConverter sc(32, 32);
    std::vector<int> hits(32 * 32, 0);
    for (const Contour* c : { &a, &b })
    {
      for (const auto& span : sc.spans({ *c }))
      {
        for (int x = span.X0; x < span.X1; ++x)
        {
          ++hits[span.Y * 32 + x];
        }
      }
    }
    int once = 0, more = 0;
    for (int h : hits)
    {
      once += h == 1 ? 1 : 0;
      more += h > 1 ? 1 : 0;
    }
    EXPECT_EQ(once, 100) << s;
    EXPECT_EQ(more, 0) << s;
  }
}

TEST(ScanConverter, AgreesWithABruteForceCountOnRandomPolygons)
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 40.0);
  ScanConverter sc(40, 40);
  for (int trial = 0; trial < 100; ++trial)
  {
    std::vector<Contour> contours(1 + trial % 3);
    for (Contour& c : contours)
    {
      c.resize(3 + trial % 6);
      for (auto& p : c)
      {
        p = { u(rng), u(rng) };
      }
    }
    std::size_t brute = 0;
    for (int y = 0; y < 40; ++y)
    {
      for (int x = 0; x < 40; ++x)
      {
        brute += inside(contours, x + 0.5, y + 0.5) ? 1 : 0;
      }
    }
    EXPECT_EQ(sc.pixelCount(contours), brute) << "trial " << trial;
  }
}

TEST(ScanConverter, BandsGiveExactlyTheSpansOfTheWhole)
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-5.0, 105.0);
  ScanConverter sc(100, 100);
  for (int trial = 0; trial < 20; ++trial)
  {
    Contour c(7);
    for (auto& p : c)
    {
      p = { u(rng), u(rng) };
    }
    const auto whole = sc.spans({ c });
    std::vector<ScanConverter::Span> pieces;
    for (int band = 0; band < 100; band += 13)
    {
      sc.convert({ c },
        band,
        band + 13,
        [&](int y, int x0, int x1) {
          pieces.push_back({ y, x0, x1 });
        });
    }
    EXPECT_EQ(pieces, whole);
  }
}

TEST(ScanConverter, SpansAreClippedToTheWindow)
{
  const Contour big = { { -10, -10 }, { 50, -10 }, { 50, 50 }, { -10, 50 } };
  ScanConverter sc(16, 8);
  EXPECT_EQ(sc.pixelCount({ big }), 16u * 8u);
}
