// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxMeshDistance.h"

#include "pxCgalPredicates.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace parallax
{
namespace
{
using Vec = std::array<double, 3>;

Vec vec(const double* p)
{
  return { p[0], p[1], p[2] };
}
Vec sub(const Vec& a, const Vec& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
Vec add(const Vec& a, const Vec& b)
{
  return { a[0] + b[0], a[1] + b[1], a[2] + b[2] };
}
Vec scale(const Vec& a, double s)
{
  return { a[0] * s, a[1] * s, a[2] * s };
}
double dot(const Vec& a, const Vec& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
double distance2(const Vec& a, const Vec& b)
{
  const Vec d = sub(a, b);
  return dot(d, d);
}

/** Ericson 5.1.5: the point of triangle abc closest to p. */
Vec closestOnTriangle(const Vec& p, const Vec& a, const Vec& b, const Vec& c)
{
  const Vec ab = sub(b, a);
  const Vec ac = sub(c, a);
  const Vec ap = sub(p, a);
  const double d1 = dot(ab, ap);
  const double d2 = dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0)
  {
    return a;
  }
  const Vec bp = sub(p, b);
  const double d3 = dot(ab, bp);
  const double d4 = dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3)
  {
    return b;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
  {
    return add(a, scale(ab, d1 / (d1 - d3)));
  }
  const Vec cp = sub(p, c);
  const double d5 = dot(ab, cp);
  const double d6 = dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6)
  {
    return c;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
  {
    return add(a, scale(ac, d2 / (d2 - d6)));
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
  {
    return add(b, scale(sub(c, b), (d4 - d3) / ((d4 - d3) + (d5 - d6))));
  }
  const double denom = 1.0 / (va + vb + vc);
  return add(a, add(scale(ab, vb * denom), scale(ac, vc * denom)));
}

/** Ericson 5.1.9: closest points of the segments p1q1 and p2q2. */
void closestOnSegments(const Vec& p1, const Vec& q1, const Vec& p2, const Vec& q2, Vec& c1, Vec& c2)
{
  const Vec d1 = sub(q1, p1);
  const Vec d2 = sub(q2, p2);
  const Vec r = sub(p1, p2);
  const double a = dot(d1, d1);
  const double e = dot(d2, d2);
  const double f = dot(d2, r);
  double s = 0.0;
  double t = 0.0;
  const double tiny = 1e-300;
  if (a <= tiny && e <= tiny)
  {
    c1 = p1;
    c2 = p2;
    return;
  }
  if (a <= tiny)
  {
    t = std::clamp(f / e, 0.0, 1.0);
  }
  else
  {
    const double c = dot(d1, r);
    if (e <= tiny)
    {
      s = std::clamp(-c / a, 0.0, 1.0);
    }
    else
    {
      const double b = dot(d1, d2);
      const double denom = a * e - b * b;
      s = denom > 0.0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0)
      {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      }
      else if (t > 1.0)
      {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  c1 = add(p1, scale(d1, s));
  c2 = add(p2, scale(d2, t));
}

bool boxesApart(const double* const a[3], const double* const b[3])
{
  for (int k = 0; k < 3; ++k)
  {
    if (std::max({ a[0][k], a[1][k], a[2][k] }) < std::min({ b[0][k], b[1][k], b[2][k] }) ||
        std::max({ b[0][k], b[1][k], b[2][k] }) < std::min({ a[0][k], a[1][k], a[2][k] }))
    {
      return true;
    }
  }
  return false;
}
} // namespace

double triangleDistance(const double* const a[3],
  const double* const b[3],
  double pa[3],
  double pb[3])
{
  const Vec ta[3] = { vec(a[0]), vec(a[1]), vec(a[2]) };
  const Vec tb[3] = { vec(b[0]), vec(b[1]), vec(b[2]) };
  double best = std::numeric_limits<double>::infinity();
  Vec bestA{};
  Vec bestB{};
  auto consider = [&](const Vec& x, const Vec& y)
  {
    const double d = distance2(x, y);
    if (d < best)
    {
      best = d;
      bestA = x;
      bestB = y;
    }
  };
  for (int i = 0; i < 3; ++i)
  {
    consider(ta[i], closestOnTriangle(ta[i], tb[0], tb[1], tb[2]));
    consider(closestOnTriangle(tb[i], ta[0], ta[1], ta[2]), tb[i]);
    for (int j = 0; j < 3; ++j)
    {
      Vec x;
      Vec y;
      closestOnSegments(ta[i], ta[(i + 1) % 3], tb[j], tb[(j + 1) % 3], x, y);
      consider(x, y);
    }
  }
  std::copy(bestA.begin(), bestA.end(), pa);
  std::copy(bestB.begin(), bestB.end(), pb);
  if (!boxesApart(a, b) && cgal::trianglesIntersect(a[0], a[1], a[2], b[0], b[1], b[2]))
  {
    return 0.0;
  }
  return std::sqrt(best);
}

MeshDistance meshDistance(const CollisionMesh& a,
  const Pose& poseA,
  const CollisionMesh& b,
  const Pose& poseB,
  double stopBelow)
{
  MeshDistance result;
  result.Distance = std::numeric_limits<double>::infinity();
  const auto& nodesA = a.bvh().nodes();
  const auto& nodesB = b.bvh().nodes();
  const auto& orderA = a.bvh().order();
  const auto& orderB = b.bvh().order();
  // World points of both meshes, transformed once.
  std::vector<Vec> worldA(a.mesh().Points.size());
  std::vector<Vec> worldB(b.mesh().Points.size());
  for (std::size_t i = 0; i < worldA.size(); ++i)
  {
    poseA.apply(a.mesh().Points[i].data(), worldA[i].data());
  }
  for (std::size_t i = 0; i < worldB.size(); ++i)
  {
    poseB.apply(b.mesh().Points[i].data(), worldB[i].data());
  }
  auto worldBox = [](const BvhNode& node, const Pose& pose, Vec& c, Vec& e)
  {
    c = pose.apply(node.Box.center());
    const auto h = node.Box.halfExtent();
    for (int i = 0; i < 3; ++i)
    {
      e[i] = std::fabs(pose.R[3 * i]) * h[0] + std::fabs(pose.R[3 * i + 1]) * h[1] +
             std::fabs(pose.R[3 * i + 2]) * h[2];
    }
  };
  // The larger of two lower bounds: the bounding spheres' gap and the world boxes' gap (the
  // spheres of long thin triangles are large, their boxes thin).
  auto lowerBound = [&](int ia, int ib)
  {
    const BvhNode& na = nodesA[static_cast<std::size_t>(ia)];
    const BvhNode& nb = nodesB[static_cast<std::size_t>(ib)];
    const Vec ca = poseA.apply(na.Sphere.Center);
    const Vec cb = poseB.apply(nb.Sphere.Center);
    const double spheres = std::sqrt(distance2(ca, cb)) - na.Sphere.Radius - nb.Sphere.Radius;
    Vec ba;
    Vec ea;
    Vec bb;
    Vec eb;
    worldBox(na, poseA, ba, ea);
    worldBox(nb, poseB, bb, eb);
    double gap2 = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      const double g = std::fabs(ba[k] - bb[k]) - ea[k] - eb[k];
      if (g > 0.0)
      {
        gap2 += g * g;
      }
    }
    return std::max(spheres, std::sqrt(gap2) * (1.0 - 1e-12));
  };
  struct Item
  {
    int A;
    int B;
    double Bound;
  };
  std::vector<Item> stack{ { 0, 0, lowerBound(0, 0) } };
  while (!stack.empty())
  {
    const Item item = stack.back();
    stack.pop_back();
    if (item.Bound >= result.Distance)
    {
      continue;
    }
    const BvhNode& na = nodesA[static_cast<std::size_t>(item.A)];
    const BvhNode& nb = nodesB[static_cast<std::size_t>(item.B)];
    if (na.leaf() && nb.leaf())
    {
      for (int i = na.First; i < na.First + na.Count; ++i)
      {
        const int ta = orderA[static_cast<std::size_t>(i)];
        const auto& tria = a.mesh().Triangles[static_cast<std::size_t>(ta)];
        const double* pa[3] = { worldA[static_cast<std::size_t>(tria[0])].data(),
          worldA[static_cast<std::size_t>(tria[1])].data(),
          worldA[static_cast<std::size_t>(tria[2])].data() };
        for (int j = nb.First; j < nb.First + nb.Count; ++j)
        {
          const int tb = orderB[static_cast<std::size_t>(j)];
          const auto& trib = b.mesh().Triangles[static_cast<std::size_t>(tb)];
          const double* pb[3] = { worldB[static_cast<std::size_t>(trib[0])].data(),
            worldB[static_cast<std::size_t>(trib[1])].data(),
            worldB[static_cast<std::size_t>(trib[2])].data() };
          // The gap between the triangles' boxes bounds their distance from below: most
          // pairs end here (cheaper than the sphere bounds for long thin triangles).
          double gap2 = 0.0;
          for (int k = 0; k < 3; ++k)
          {
            const double g = std::max(std::min({ pb[0][k], pb[1][k], pb[2][k] }) -
                                        std::max({ pa[0][k], pa[1][k], pa[2][k] }),
              std::min({ pa[0][k], pa[1][k], pa[2][k] }) -
                std::max({ pb[0][k], pb[1][k], pb[2][k] }));
            if (g > 0.0)
            {
              gap2 += g * g;
            }
          }
          if (gap2 >= result.Distance * result.Distance)
          {
            continue;
          }
          double x[3];
          double y[3];
          ++result.TriangleTests;
          const double d = triangleDistance(pa, pb, x, y);
          if (d < result.Distance)
          {
            result.Distance = d;
            result.PointA = { x[0], x[1], x[2] };
            result.PointB = { y[0], y[1], y[2] };
            result.TriangleA = ta;
            result.TriangleB = tb;
          }
        }
      }
      if (result.Distance <= 0.0 || result.Distance < stopBelow)
      {
        break;
      }
      continue;
    }
    // Descend the larger node; the nearer child pair goes on top of the stack.
    const bool splitA = nb.leaf() || (!na.leaf() && na.Sphere.Radius > nb.Sphere.Radius);
    Item first = splitA ? Item{ na.Left, item.B, 0.0 } : Item{ item.A, nb.Left, 0.0 };
    Item second = splitA ? Item{ na.Right, item.B, 0.0 } : Item{ item.A, nb.Right, 0.0 };
    first.Bound = lowerBound(first.A, first.B);
    second.Bound = lowerBound(second.A, second.B);
    if (first.Bound < second.Bound)
    {
      std::swap(first, second);
    }
    stack.push_back(first);
    stack.push_back(second);
  }
  return result;
}
} // namespace parallax
