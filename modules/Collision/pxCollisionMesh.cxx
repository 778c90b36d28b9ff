// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxCollisionMesh.h"

#include "pxCgalPredicates.h"
#include "pxError.h"

#include <cmath>

namespace parallax
{
struct CollisionMesh::Internal
{
  std::mutex Lock;
  std::unique_ptr<cgal::InsideOracle> Oracle; // built on first use, in the mesh's own frame
};

CollisionMesh::CollisionMesh(TriangleMesh mesh, std::string name, int leafSize)
  : Name(std::move(name))
  , Geometry(std::move(mesh))
  , Impl(new Internal)
{
  this->Geometry.validate(this->Name);
  std::vector<int> good;
  good.reserve(this->Geometry.Triangles.size());
  for (std::size_t i = 0; i < this->Geometry.Triangles.size(); ++i)
  {
    const auto& t = this->Geometry.Triangles[i];
    if (cgal::collinear(this->Geometry.Points[t[0]].data(),
          this->Geometry.Points[t[1]].data(),
          this->Geometry.Points[t[2]].data()))
    {
      this->Degenerate.push_back(static_cast<int>(i));
    }
    else
    {
      good.push_back(static_cast<int>(i));
    }
  }
  if (good.empty())
  {
    throw Error(this->Name, "every triangle is degenerate (collinear corners)");
  }
  this->Hierarchy = Bvh(this->Geometry.Points, this->Geometry.Triangles, good, leafSize);
  this->Closed =
    this->Degenerate.empty() && cgal::isClosedMesh(this->Geometry.Points, this->Geometry.Triangles);
  this->Sphere = this->Hierarchy.nodes().front().Sphere;
}

CollisionMesh::~CollisionMesh() = default;

void CollisionMesh::prepareContainment() const
{
  if (!this->Closed)
  {
    return;
  }
  std::lock_guard<std::mutex> guard(this->Impl->Lock);
  if (!this->Impl->Oracle)
  {
    this->Impl->Oracle.reset(
      new cgal::InsideOracle(this->Geometry.Points, this->Geometry.Triangles));
  }
}

bool CollisionMesh::contains(const Pose& pose, const double p[3]) const
{
  if (!this->Closed)
  {
    throw Error(this->Name, "containment needs a closed mesh");
  }
  std::lock_guard<std::mutex> guard(this->Impl->Lock);
  if (!this->Impl->Oracle)
  {
    this->Impl->Oracle.reset(
      new cgal::InsideOracle(this->Geometry.Points, this->Geometry.Triangles));
  }
  if (pose.isIdentity())
  {
    return this->Impl->Oracle->contains(p);
  }
  // The point is taken into the mesh's own frame (one inverse transform), where the
  // Side_of_triangle_mesh oracle and its AABB tree are built once.
  const auto local = pose.inverse().apply(std::array<double, 3>{ p[0], p[1], p[2] });
  return this->Impl->Oracle->contains(local.data());
}
} // namespace parallax
