// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxPenetration.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace parallax
{
namespace
{
using Vec = std::array<double, 3>;

Vec unit(const Vec& v)
{
  const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (!(l > 0.0))
  {
    return { 0, 0, 0 };
  }
  return { v[0] / l, v[1] / l, v[2] / l };
}

Vec triangleNormal(const CollisionMesh& mesh, const Pose& pose, int t)
{
  const auto& tri = mesh.mesh().Triangles[static_cast<std::size_t>(t)];
  const Vec p0 = pose.apply(mesh.mesh().Points[static_cast<std::size_t>(tri[0])]);
  const Vec p1 = pose.apply(mesh.mesh().Points[static_cast<std::size_t>(tri[1])]);
  const Vec p2 = pose.apply(mesh.mesh().Points[static_cast<std::size_t>(tri[2])]);
  const Vec e1{ p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2] };
  const Vec e2{ p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2] };
  return unit({ e1[1] * e2[2] - e1[2] * e2[1],
    e1[2] * e2[0] - e1[0] * e2[2],
    e1[0] * e2[1] - e1[1] * e2[0] });
}
/** The three edge vectors of triangle t of mesh, from its world points. */
std::array<Vec, 3> triangleEdges(const TriangleMesh& mesh, const std::vector<Vec>& world, int t)
{
  const auto& tri = mesh.Triangles[static_cast<std::size_t>(t)];
  std::array<Vec, 3> edges;
  for (std::size_t e = 0; e < 3; ++e)
  {
    const Vec& p = world[static_cast<std::size_t>(tri[e])];
    const Vec& q = world[static_cast<std::size_t>(tri[(e + 1) % 3])];
    edges[e] = { q[0] - p[0], q[1] - p[1], q[2] - p[2] };
  }
  return edges;
}
} // namespace

Penetration penetration(const CollisionMesh& a,
  const Pose& poseA,
  const CollisionMesh& b,
  const Pose& poseB)
{
  Penetration result;
  NarrowPhaseOptions options;
  options.ComputeContacts = true;
  const MeshContact contact = collide(a, poseA, b, poseB, options);
  result.Collide = contact.Collide;
  result.Kind = contact.Kind;
  if (!contact.Collide)
  {
    return result;
  }
  std::vector<Vec> worldA;
  std::vector<Vec> worldB;
  for (const auto& p : a.mesh().Points)
  {
    worldA.push_back(poseA.apply(p));
  }
  for (const auto& p : b.mesh().Points)
  {
    worldB.push_back(poseB.apply(p));
  }
  const Vec ca = poseA.apply(a.sphere().Center);
  const Vec cb = poseB.apply(b.sphere().Center);
  // Candidate directions: the line of centres and the normals of the intersecting triangles
  // (at most 64 pairs, evenly spread over the list).
  std::vector<Vec> candidates;
  const Vec centres = unit({ cb[0] - ca[0], cb[1] - ca[1], cb[2] - ca[2] });
  if (centres != Vec{ 0, 0, 0 })
  {
    candidates.push_back(centres);
  }
  const std::size_t pairs = contact.TrianglePairs.size();
  const std::size_t stride = std::max<std::size_t>(1, pairs / 64);
  for (std::size_t k = 0; k < pairs; k += stride)
  {
    candidates.push_back(triangleNormal(a, poseA, contact.TrianglePairs[k].first));
    candidates.push_back(triangleNormal(b, poseB, contact.TrianglePairs[k].second));
  }
  // Edge-edge directions (the separating-axis theorem's third family): the cross products of
  // the edges of A's and B's intersecting triangles (at most 16 pairs, evenly spread).
  const std::size_t edgeStride = std::max<std::size_t>(1, pairs / 16);
  for (std::size_t k = 0; k < pairs; k += edgeStride)
  {
    const auto ea = triangleEdges(a.mesh(), worldA, contact.TrianglePairs[k].first);
    const auto eb = triangleEdges(b.mesh(), worldB, contact.TrianglePairs[k].second);
    for (const Vec& u : ea)
    {
      for (const Vec& v : eb)
      {
        const Vec c{
          u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]
        };
        // Parallel edges span no axis; tiny cross products are dominated by rounding.
        const double lu = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
        const double lv = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        if (std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]) > 1e-9 * lu * lv)
        {
          candidates.push_back(unit(c));
        }
      }
    }
  }
  // Identical directions (shared edges of neighbouring triangles) are projected once.
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  if (candidates.empty())
  {
    candidates.push_back({ 0, 0, 1 });
  }
  double best = std::numeric_limits<double>::infinity();
  for (const Vec& c : candidates)
  {
    for (double sign : { 1.0, -1.0 })
    {
      const Vec n{ sign * c[0], sign * c[1], sign * c[2] };
      double maxA = -std::numeric_limits<double>::infinity();
      double minB = std::numeric_limits<double>::infinity();
      for (const Vec& p : worldA)
      {
        maxA = std::max(maxA, p[0] * n[0] + p[1] * n[1] + p[2] * n[2]);
      }
      for (const Vec& p : worldB)
      {
        minB = std::min(minB, p[0] * n[0] + p[1] * n[1] + p[2] * n[2]);
      }
      const double depth = maxA - minB;
      if (depth < best)
      {
        best = depth;
        result.Normal = n;
      }
    }
  }
  result.Depth = std::max(0.0, best);
  if (!contact.Segments.empty())
  {
    Vec sum{ 0, 0, 0 };
    for (const auto& s : contact.Segments)
    {
      for (int k = 0; k < 3; ++k)
      {
        sum[static_cast<std::size_t>(k)] +=
          0.5 * (s.P[static_cast<std::size_t>(k)] + s.Q[static_cast<std::size_t>(k)]);
      }
    }
    const double n = double(contact.Segments.size());
    result.Point = { sum[0] / n, sum[1] / n, sum[2] / n };
  }
  else
  {
    result.Point = contact.Kind == ContactKind::FirstInsideSecond ? ca : cb;
  }
  return result;
}
} // namespace parallax
