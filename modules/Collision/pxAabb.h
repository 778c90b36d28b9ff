// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxAabb_h
#define pxAabb_h

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace parallax
{
/**
 * An axis-aligned bounding box, closed: boxes that only touch overlap. As a bounding volume it
 * is conservative: "no" means the contents cannot touch, "yes" only "maybe".
 */
struct Aabb
{
  std::array<double, 3> Min{ std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::infinity() };
  std::array<double, 3> Max{ -std::numeric_limits<double>::infinity(),
    -std::numeric_limits<double>::infinity(),
    -std::numeric_limits<double>::infinity() };

  bool empty() const { return !(this->Min[0] <= this->Max[0]); }
  void add(const double p[3])
  {
    for (int k = 0; k < 3; ++k)
    {
      this->Min[k] = std::min(this->Min[k], p[k]);
      this->Max[k] = std::max(this->Max[k], p[k]);
    }
  }
  void add(const std::array<double, 3>& p) { this->add(p.data()); }
  void add(const Aabb& b)
  {
    for (int k = 0; k < 3; ++k)
    {
      this->Min[k] = std::min(this->Min[k], b.Min[k]);
      this->Max[k] = std::max(this->Max[k], b.Max[k]);
    }
  }
  void inflate(double d)
  {
    for (int k = 0; k < 3; ++k)
    {
      this->Min[k] -= d;
      this->Max[k] += d;
    }
  }
  bool overlaps(const Aabb& b) const
  {
    return this->Min[0] <= b.Max[0] && b.Min[0] <= this->Max[0] && this->Min[1] <= b.Max[1] &&
           b.Min[1] <= this->Max[1] && this->Min[2] <= b.Max[2] && b.Min[2] <= this->Max[2];
  }
  bool contains(const Aabb& b) const
  {
    return this->Min[0] <= b.Min[0] && b.Max[0] <= this->Max[0] && this->Min[1] <= b.Min[1] &&
           b.Max[1] <= this->Max[1] && this->Min[2] <= b.Min[2] && b.Max[2] <= this->Max[2];
  }
  std::array<double, 3> center() const
  {
    return { 0.5 * (this->Min[0] + this->Max[0]),
      0.5 * (this->Min[1] + this->Max[1]),
      0.5 * (this->Min[2] + this->Max[2]) };
  }
  std::array<double, 3> halfExtent() const
  {
    return { 0.5 * (this->Max[0] - this->Min[0]),
      0.5 * (this->Max[1] - this->Min[1]),
      0.5 * (this->Max[2] - this->Min[2]) };
  }
};

/** A bounding sphere (closed; the test allows a relative 1e-12 for rounding, so it never says
 * "no" for spheres that touch). */
struct BoundingSphere
{
  std::array<double, 3> Center{ 0, 0, 0 };
  double Radius = 0.0;

  bool overlaps(const BoundingSphere& b) const
  {
    const double dx = this->Center[0] - b.Center[0];
    const double dy = this->Center[1] - b.Center[1];
    const double dz = this->Center[2] - b.Center[2];
    const double r = this->Radius + b.Radius;
    return dx * dx + dy * dy + dz * dz <= r * r * (1.0 + 1e-12);
  }
};
} // namespace parallax

#endif
