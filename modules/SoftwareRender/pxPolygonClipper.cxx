// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxPolygonClipper.h"

#include <algorithm>

namespace parallax
{
namespace
{
/** Put an intersection exactly on its plane (x = -w, x = w, ...), so that rounding never
 * leaves it a hair outside. */
void snap(Vec4& c, PolygonClipper::Plane plane)
{
  const int axis = plane / 2;
  c[axis] = (plane % 2 == 0) ? -c[3] : c[3];
}
} // namespace

double PolygonClipper::distance(const Vec4& c, Plane plane)
{
  switch (plane)
  {
    case Left:
      return c[3] + c[0];
    case Right:
      return c[3] - c[0];
    case Bottom:
      return c[3] + c[1];
    case Top:
      return c[3] - c[1];
    case Near:
      return c[3] + c[2];
    default:
      return c[3] - c[2];
  }
}

std::uint8_t PolygonClipper::outcode(const Vec4& c)
{
  std::uint8_t code = 0;
  for (int p = Left; p <= Far; ++p)
  {
    if (distance(c, static_cast<Plane>(p)) < 0.0)
    {
      code = static_cast<std::uint8_t>(code | (1u << p));
    }
  }
  return code;
}

namespace
{
/** One Sutherland-Hodgman pass with the signed distance d(vertex) and a snap for I. */
template<typename Distance, typename Snap>
std::vector<ClipVertex> clipPass(const std::vector<ClipVertex>& polygon,
  Distance distance,
  Snap snapOnto)
{
  std::vector<ClipVertex> out;
  const std::size_t n = polygon.size();
  if (n == 0)
  {
    return out;
  }
  out.reserve(n + 2);
  const ClipVertex* s = &polygon[n - 1];
  double ds = distance(s->Clip);
  for (std::size_t i = 0; i < n; ++i)
  {
    const ClipVertex* p = &polygon[i];
    const double dp = distance(p->Clip);
    if ((ds > 0.0 && dp < 0.0) || (ds < 0.0 && dp > 0.0))
    {
      // From the inside vertex towards the outside one, whichever way the edge runs.
      const bool sInside = ds > 0.0;
      const ClipVertex& in = sInside ? *s : *p;
      const ClipVertex& outside = sInside ? *p : *s;
      const double dIn = sInside ? ds : dp;
      const double dOut = sInside ? dp : ds;
      ClipVertex v = ClipVertex::lerp(in, outside, dIn / (dIn - dOut));
      snapOnto(v.Clip);
      out.push_back(v);
    }
    if (dp >= 0.0)
    {
      out.push_back(*p);
    }
    s = p;
    ds = dp;
  }
  return out;
}
} // namespace

double PolygonClipper::distance(const Vec4& c, const Vec4& q)
{
  return q[0] * c[0] + q[1] * c[1] + q[2] * c[2] + q[3] * c[3];
}

std::vector<ClipVertex> PolygonClipper::clipAgainst(const std::vector<ClipVertex>& polygon,
  const Vec4& plane)
{
  return clipPass(
    polygon, [&plane](const Vec4& c) { return distance(c, plane); }, [](Vec4&) {});
}

bool PolygonClipper::clipSegment(ClipVertex& a, ClipVertex& b, const std::vector<Vec4>& planes)
{
  const ClipVertex a0 = a, b0 = b;
  double t0 = 0.0, t1 = 1.0;
  for (const Vec4& q : planes)
  {
    const double da = distance(a0.Clip, q);
    const double db = distance(b0.Clip, q);
    if (da < 0.0 && db < 0.0)
    {
      return false;
    }
    if (da < 0.0)
    {
      t0 = std::max(t0, da / (da - db));
    }
    else if (db < 0.0)
    {
      t1 = std::min(t1, da / (da - db));
    }
  }
  if (t0 > t1)
  {
    return false;
  }
  if (t0 > 0.0)
  {
    a = ClipVertex::lerp(a0, b0, t0);
  }
  if (t1 < 1.0)
  {
    b = ClipVertex::lerp(a0, b0, t1);
  }
  return true;
}

std::vector<ClipVertex> PolygonClipper::clipAgainst(const std::vector<ClipVertex>& polygon,
  Plane plane)
{
  return clipPass(
    polygon,
    [plane](const Vec4& c) { return distance(c, plane); },
    [plane](Vec4& c) { snap(c, plane); });
}

std::vector<ClipVertex> PolygonClipper::clip(const std::vector<ClipVertex>& polygon)
{
  std::uint8_t any = 0;
  for (const ClipVertex& v : polygon)
  {
    any = static_cast<std::uint8_t>(any | outcode(v.Clip));
  }
  std::vector<ClipVertex> current = polygon;
  for (int p = Left; p <= Far && current.size() >= 3; ++p)
  {
    if (any & (1u << p))
    {
      current = clipAgainst(current, static_cast<Plane>(p));
    }
  }
  if (current.size() < 3)
  {
    current.clear();
  }
  return current;
}

bool PolygonClipper::clipSegment(ClipVertex& a, ClipVertex& b)
{
  // Liang-Barsky in homogeneous coordinates: the same signed distances, one parameter range.
  const ClipVertex a0 = a, b0 = b;
  double t0 = 0.0, t1 = 1.0;
  for (int p = Left; p <= Far; ++p)
  {
    const double da = distance(a0.Clip, static_cast<Plane>(p));
    const double db = distance(b0.Clip, static_cast<Plane>(p));
    if (da < 0.0 && db < 0.0)
    {
      return false;
    }
    if (da < 0.0)
    {
      t0 = std::max(t0, da / (da - db));
    }
    else if (db < 0.0)
    {
      t1 = std::min(t1, da / (da - db));
    }
  }
  if (t0 > t1)
  {
    return false;
  }
  if (t0 > 0.0)
  {
    a = ClipVertex::lerp(a0, b0, t0);
  }
  if (t1 < 1.0)
  {
    b = ClipVertex::lerp(a0, b0, t1);
  }
  return true;
}
} // namespace parallax
