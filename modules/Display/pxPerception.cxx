// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxPerception.h"

#include "pxVectorMath.h"

#include <cmath>

namespace parallax
{
namespace
{
/** Where the ray from eye through p meets the screen plane; false if parallel. */
bool onScreen(const Screen& s, const Vec3& eye, const Vec3& p, Vec3& hit)
{
  const Vec3 n = s.normal(), dir = sub(p, eye);
  const double denom = dot(n, dir);
  if (std::abs(denom) < 1e-15)
  {
    return false;
  }
  const double t = dot(n, sub(s.LowerLeft, eye)) / denom;
  hit = addScaled(eye, dir, t);
  return true;
}
} // namespace

Perception::Result Perception::perceive(const Screen& screen,
  const Vec3& assumedLeft,
  const Vec3& assumedRight,
  const Vec3& trueLeft,
  const Vec3& trueRight,
  const Vec3& point)
{
  Result r;
  Vec3 sl, sr;
  if (!onScreen(screen, assumedLeft, point, sl) || !onScreen(screen, assumedRight, point, sr))
  {
    return r;
  }
  // Closest points of the lines trueLeft + a u and trueRight + b v.
  const Vec3 u = sub(sl, trueLeft), v = sub(sr, trueRight), w0 = sub(trueLeft, trueRight);
  const double a = dot(u, u), b = dot(u, v), c = dot(v, v), d = dot(u, w0), e = dot(v, w0);
  const double denom = a * c - b * b;
  if (std::abs(denom) < 1e-18 * a * c)
  {
    return r; // parallel viewing rays: perceived at infinity
  }
  const double s = (b * e - c * d) / denom, t = (a * e - b * d) / denom;
  const Vec3 p1 = addScaled(trueLeft, u, s), p2 = addScaled(trueRight, v, t);
  r.Valid = true;
  r.Perceived = { (p1[0] + p2[0]) / 2, (p1[1] + p2[1]) / 2, (p1[2] + p2[2]) / 2 };
  const Vec3 gap = sub(p1, p2);
  r.Gap = std::sqrt(dot(gap, gap));
  return r;
}

std::vector<Perception::Sample> Perception::curve(const Screen& screen,
  const Vec3& assumedLeft,
  const Vec3& assumedRight,
  const Vec3& trueLeft,
  const Vec3& trueRight,
  double behind,
  double front,
  int count)
{
  std::vector<Sample> out;
  const Vec3 c = screen.centre(), n = screen.normal(), right = screen.right(), up = screen.up();
  for (int i = 0; i < count; ++i)
  {
    const double dist = -behind + (front + behind) * i / std::max(1, count - 1);
    const Vec3 p = addScaled(c, n, dist);
    const Result r = perceive(screen, assumedLeft, assumedRight, trueLeft, trueRight, p);
    if (!r.Valid)
    {
      continue;
    }
    const Vec3 dev = sub(r.Perceived, p);
    out.push_back({ dist, p, r.Perceived, dot(dev, right), dot(dev, up), dot(dev, n), r.Gap });
  }
  return out;
}
} // namespace parallax
