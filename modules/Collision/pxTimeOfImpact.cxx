// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxTimeOfImpact.h"

#include "pxAabb.h"
#include "pxMeshDistance.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace parallax
{
namespace
{
/** Largest distance of a vertex of mesh from centre (both in the mesh's frame), bounded. */
double reach(const CollisionMesh& mesh, const std::array<double, 3>& centre)
{
  const auto& s = mesh.sphere();
  const double dx = s.Center[0] - centre[0];
  const double dy = s.Center[1] - centre[1];
  const double dz = s.Center[2] - centre[2];
  return (s.Radius + std::sqrt(dx * dx + dy * dy + dz * dz)) * (1.0 + 1e-12);
}

/** The vertices of mesh at pose within slack of its extreme along n: their mean and extent. */
std::pair<std::array<double, 3>, double> supportFeature(const CollisionMesh& mesh,
  const Pose& pose,
  const std::array<double, 3>& n,
  double slack)
{
  std::vector<std::array<double, 3>> points;
  double best = -1e300;
  for (const auto& p : mesh.mesh().Points)
  {
    const auto w = pose.apply(p);
    best = std::max(best, w[0] * n[0] + w[1] * n[1] + w[2] * n[2]);
    points.push_back(w);
  }
  Aabb box;
  std::array<double, 3> sum{ 0, 0, 0 };
  double count = 0.0;
  for (const auto& w : points)
  {
    if (w[0] * n[0] + w[1] * n[1] + w[2] * n[2] >= best - slack)
    {
      box.add(w);
      for (int k = 0; k < 3; ++k)
      {
        sum[k] += w[k];
      }
      count += 1.0;
    }
  }
  const auto e = box.halfExtent();
  return { { sum[0] / count, sum[1] / count, sum[2] / count },
    std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]) };
}
} // namespace

TimeOfImpact timeOfImpact(const CollisionMesh& a,
  const RigidMotion& motionA,
  const CollisionMesh& b,
  const RigidMotion& motionB,
  const TimeOfImpactOptions& options)
{
  TimeOfImpact result;
  const double ra = reach(a, motionA.Centre);
  const double rb = reach(b, motionB.Centre);
  double tolerance = options.Tolerance > 0.0
                       ? options.Tolerance
                       : 1e-6 * std::max(a.sphere().Radius, b.sphere().Radius);
  const std::array<double, 3> rel{ motionA.Displacement[0] - motionB.Displacement[0],
    motionA.Displacement[1] - motionB.Displacement[1],
    motionA.Displacement[2] - motionB.Displacement[2] };
  const double mu = std::sqrt(rel[0] * rel[0] + rel[1] * rel[1] + rel[2] * rel[2]) +
                    std::fabs(motionA.Angle) * ra + std::fabs(motionB.Angle) * rb;
  double s = 0.0;
  for (;;)
  {
    const MeshDistance d = meshDistance(a, motionA.at(s), b, motionB.at(s), tolerance);
    ++result.Iterations;
    result.TriangleTests += d.TriangleTests;
    result.Distance = d.Distance;
    result.PointA = d.PointA;
    result.PointB = d.PointB;
    result.S = s;
    if (result.Iterations == 1 && d.Distance > 0.0 && d.Distance <= tolerance)
    {
      // Starting closer than the tolerance (e.g. resting where the last contact put them):
      // contact means coming within half the initial distance.
      tolerance = 0.5 * d.Distance;
    }
    if (d.Distance <= tolerance)
    {
      result.Hit = true;
      break;
    }
    if (mu <= 0.0 || s >= 1.0)
    {
      result.S = 1.0;
      break;
    }
    if (result.Iterations >= options.MaxIterations)
    {
      result.Hit = true;
      result.Converged = false;
      break;
    }
    if (options.Deadline != std::chrono::steady_clock::time_point::max() &&
        std::chrono::steady_clock::now() >= options.Deadline)
    {
      result.Interrupted = true; // safe up to s, the rest untested
      break;
    }
    // Nothing can close the gap d faster than mu: the contact is no earlier than s + d / mu.
    // Advancing to just short of tolerance below the gap keeps the stop distance positive.
    s = std::min(1.0, s + (d.Distance - 0.5 * tolerance) / mu);
  }
  const std::array<double, 3> n{ result.PointB[0] - result.PointA[0],
    result.PointB[1] - result.PointA[1],
    result.PointB[2] - result.PointA[2] };
  const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (l > 0.0)
  {
    result.Normal = { n[0] / l, n[1] / l, n[2] / l };
  }
  result.Point = { 0.5 * (result.PointA[0] + result.PointB[0]),
    0.5 * (result.PointA[1] + result.PointB[1]),
    0.5 * (result.PointA[2] + result.PointB[2]) };
  if (result.Hit && l > 0.0)
  {
    const double slack = 4.0 * tolerance + 1e-9 * (ra + rb);
    const auto& nn = result.Normal;
    const auto fa = supportFeature(a, motionA.at(result.S), nn, slack);
    const auto fb = supportFeature(b, motionB.at(result.S), { -nn[0], -nn[1], -nn[2] }, slack);
    result.Point = fa.second <= fb.second ? fa.first : fb.first;
  }
  return result;
}
} // namespace parallax
