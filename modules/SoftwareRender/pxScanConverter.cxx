// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxScanConverter.h"

#include <algorithm>
#include <climits>
#include <cmath>

namespace parallax
{
ScanConverter::ScanConverter(int width, int height)
  : Width(width)
  , Height(height)
{
}

void ScanConverter::convert(const std::vector<Contour>& contours,
  int rowBegin,
  int rowEnd,
  const SpanFunction& f)
{
  this->EdgeTable.clear();
  this->Active.clear();
  int yMin = INT_MAX, yMax = INT_MIN;
  for (const Contour& c : contours)
  {
    const std::size_t n = c.size();
    for (std::size_t i = 0; i < n; ++i)
    {
      const Point& a = c[i];
      const Point& b = c[(i + 1) % n];
      if (a[1] == b[1])
      {
        continue; // horizontal: crosses no scanline centre (or lies on one: half-open rule)
      }
      const Point& lo = a[1] < b[1] ? a : b;
      const Point& hi = a[1] < b[1] ? b : a;
      // Scanlines j with lo.y <= j + 0.5 < hi.y.
      const int ys = static_cast<int>(std::ceil(lo[1] - 0.5));
      const int ye = static_cast<int>(std::ceil(hi[1] - 0.5));
      if (ys >= ye)
      {
        continue;
      }
      const double slope = (hi[0] - lo[0]) / (hi[1] - lo[1]);
      this->EdgeTable.push_back({ ys, ye, lo[0] + (ys + 0.5 - lo[1]) * slope, slope });
      yMin = std::min(yMin, ys);
      yMax = std::max(yMax, ye);
    }
  }
  if (this->EdgeTable.empty())
  {
    return;
  }
  std::stable_sort(this->EdgeTable.begin(),
    this->EdgeTable.end(),
    [](const Edge& a, const Edge& b) { return a.YStart < b.YStart; });
  const int last = std::min({ yMax, rowEnd, this->Height });
  std::size_t next = 0;
  for (int y = yMin; y < last; ++y)
  {
    // Enter the edges that start here, drop the ones that ended.
    while (next < this->EdgeTable.size() && this->EdgeTable[next].YStart == y)
    {
      this->Active.push_back(this->EdgeTable[next++]);
    }
    this->Active.erase(
      std::remove_if(
        this->Active.begin(), this->Active.end(), [y](const Edge& e) { return e.YEnd <= y; }),
      this->Active.end());
    if (y >= rowBegin && y >= 0)
    {
      // Insertion sort by x.
      for (std::size_t i = 1; i < this->Active.size(); ++i)
      {
        const Edge e = this->Active[i];
        std::size_t j = i;
        while (j > 0 && this->Active[j - 1].X > e.X)
        {
          this->Active[j] = this->Active[j - 1];
          --j;
        }
        this->Active[j] = e;
      }
      for (std::size_t i = 0; i + 1 < this->Active.size(); i += 2)
      {
        // Centres i + 0.5 in [xl, xr).
        int x0 = static_cast<int>(std::ceil(this->Active[i].X - 0.5));
        int x1 = static_cast<int>(std::ceil(this->Active[i + 1].X - 0.5));
        x0 = std::max(x0, 0);
        x1 = std::min(x1, this->Width);
        if (x0 < x1)
        {
          f(y, x0, x1);
        }
      }
    }
    for (Edge& e : this->Active)
    {
      e.X += e.Slope; // DDA step
    }
  }
}

std::vector<ScanConverter::Span> ScanConverter::spans(const std::vector<Contour>& contours)
{
  std::vector<Span> out;
  this->convert(contours,
    0,
    this->Height,
    [&out](int y, int x0, int x1) {
      out.push_back({ y, x0, x1 });
    });
  return out;
}

std::size_t ScanConverter::pixelCount(const std::vector<Contour>& contours)
{
  std::size_t n = 0;
  this->convert(contours,
    0,
    this->Height,
    [&n](int, int x0, int x1) { n += static_cast<std::size_t>(x1 - x0); });
  return n;
}
} // namespace parallax
