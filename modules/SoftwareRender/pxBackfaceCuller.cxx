// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxBackfaceCuller.h"

namespace parallax
{
Vec3 BackfaceCuller::polygonNormal(const Vec3& p0, const Vec3& p1, const Vec3& p2)
{
  const Vec3 v1{ p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2] };
  const Vec3 v2{ p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2] };
  return {
    v1[1] * v2[2] - v1[2] * v2[1], v1[2] * v2[0] - v1[0] * v2[2], v1[0] * v2[1] - v1[1] * v2[0]
  };
}

bool BackfaceCuller::isBackFace(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& eye)
{
  const Vec3 np = polygonNormal(p0, p1, p2);
  const Vec3 n{ eye[0] - p0[0], eye[1] - p0[1], eye[2] - p0[2] };
  return np[0] * n[0] + np[1] * n[1] + np[2] * n[2] <= 0.0;
}

std::size_t BackfaceCuller::countBackFaces(const std::vector<Vec3>& points,
  const std::vector<std::array<int, 3>>& triangles,
  const Vec3& eye)
{
  std::size_t count = 0;
  for (const auto& t : triangles)
  {
    count += isBackFace(points[t[0]], points[t[1]], points[t[2]], eye) ? 1 : 0;
  }
  return count;
}
} // namespace parallax
