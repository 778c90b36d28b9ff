// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxTriangleMesh.h"

#include "pxError.h"

#include <cmath>
#include <map>
#include <utility>

namespace parallax
{
Aabb TriangleMesh::bounds() const
{
  Aabb box;
  for (const auto& p : this->Points)
  {
    box.add(p);
  }
  return box;
}

void TriangleMesh::validate(const std::string& subject) const
{
  if (this->Triangles.empty())
  {
    throw Error(subject, "the mesh has no triangles");
  }
  for (std::size_t i = 0; i < this->Points.size(); ++i)
  {
    const auto& p = this->Points[i];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      throw Error(subject, "point " + std::to_string(i) + " has a NaN or infinite coordinate");
    }
  }
  const auto n = static_cast<long long>(this->Points.size());
  for (std::size_t i = 0; i < this->Triangles.size(); ++i)
  {
    for (int v : this->Triangles[i])
    {
      if (v < 0 || v >= n)
      {
        throw Error(subject,
          "triangle " + std::to_string(i) + " refers to point " + std::to_string(v) +
            " but the mesh has " + std::to_string(n) + " points");
      }
    }
  }
}

TriangleMesh TriangleMesh::box(const std::array<double, 3>& min, const std::array<double, 3>& max)
{
  TriangleMesh mesh;
  for (int i = 0; i < 8; ++i)
  {
    mesh.Points.push_back(
      { (i & 1) ? max[0] : min[0], (i & 2) ? max[1] : min[1], (i & 4) ? max[2] : min[2] });
  }
  // Outward-facing quads split into two triangles each.
  const int quads[6][4] = {
    { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 }, { 0, 4, 6, 2 }, { 1, 3, 7, 5 }
  };
  for (const auto& q : quads)
  {
    mesh.Triangles.push_back({ q[0], q[1], q[2] });
    mesh.Triangles.push_back({ q[0], q[2], q[3] });
  }
  return mesh;
}

TriangleMesh TriangleMesh::icosphere(const std::array<double, 3>& center,
  double radius,
  int subdivisions)
{
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<std::array<double, 3>> unit = { { -1, g, 0 },
    { 1, g, 0 },
    { -1, -g, 0 },
    { 1, -g, 0 },
    { 0, -1, g },
    { 0, 1, g },
    { 0, -1, -g },
    { 0, 1, -g },
    { g, 0, -1 },
    { g, 0, 1 },
    { -g, 0, -1 },
    { -g, 0, 1 } };
  std::vector<std::array<int, 3>> tris = { { 0, 11, 5 },
    { 0, 5, 1 },
    { 0, 1, 7 },
    { 0, 7, 10 },
    { 0, 10, 11 },
    { 1, 5, 9 },
    { 5, 11, 4 },
    { 11, 10, 2 },
    { 10, 7, 6 },
    { 7, 1, 8 },
    { 3, 9, 4 },
    { 3, 4, 2 },
    { 3, 2, 6 },
    { 3, 6, 8 },
    { 3, 8, 9 },
    { 4, 9, 5 },
    { 2, 4, 11 },
    { 6, 2, 10 },
    { 8, 6, 7 },
    { 9, 8, 1 } };
  auto normalise = [](std::array<double, 3> p)
  {
    const double l = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    return std::array<double, 3>{ p[0] / l, p[1] / l, p[2] / l };
  };
  for (auto& p : unit)
  {
    p = normalise(p);
  }
  for (int s = 0; s < subdivisions; ++s)
  {
    std::map<std::pair<int, int>, int> middle;
    auto mid = [&](int a, int b)
    {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      const auto found = middle.find(key);
      if (found != middle.end())
      {
        return found->second;
      }
      const auto& pa = unit[static_cast<std::size_t>(a)];
      const auto& pb = unit[static_cast<std::size_t>(b)];
      unit.push_back(normalise({ pa[0] + pb[0], pa[1] + pb[1], pa[2] + pb[2] }));
      const int index = static_cast<int>(unit.size()) - 1;
      middle.emplace(key, index);
      return index;
    };
    std::vector<std::array<int, 3>> next;
    for (const auto& t : tris)
    {
      const int ab = mid(t[0], t[1]);
      const int bc = mid(t[1], t[2]);
      const int ca = mid(t[2], t[0]);
      next.push_back({ t[0], ab, ca });
      next.push_back({ t[1], bc, ab });
      next.push_back({ t[2], ca, bc });
      next.push_back({ ab, bc, ca });
    }
    tris = std::move(next);
  }
  TriangleMesh mesh;
  for (const auto& p : unit)
  {
    mesh.Points.push_back(
      { center[0] + radius * p[0], center[1] + radius * p[1], center[2] + radius * p[2] });
  }
  mesh.Triangles = std::move(tris);
  return mesh;
}
} // namespace parallax
