// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxNarrowPhase.h"

#include "pxCgalPredicates.h"

#include <algorithm>
#include <cmath>

namespace parallax
{
namespace
{
/** Points of a mesh at a pose, transformed on first use (Pose::apply) and cached per thread. */
class WorldPoints
{
public:
  WorldPoints(const TriangleMesh& mesh, const Pose& pose, int slot)
    : Points(mesh.Points)
    , Where(pose)
    , Identity(pose.isIdentity())
    , Slot(cache(slot))
  {
    if (this->Identity)
    {
      return;
    }
    if (this->Slot.Stamp.size() < this->Points.size())
    {
      this->Slot.Stamp.assign(this->Points.size(), 0);
      this->Slot.P.resize(this->Points.size());
    }
    if (++this->Slot.Generation == 0)
    {
      std::fill(this->Slot.Stamp.begin(), this->Slot.Stamp.end(), 0U);
      this->Slot.Generation = 1;
    }
  }

  const double* operator()(int v)
  {
    const auto i = static_cast<std::size_t>(v);
    if (this->Identity)
    {
      return this->Points[i].data();
    }
    if (this->Slot.Stamp[i] != this->Slot.Generation)
    {
      this->Where.apply(this->Points[i].data(), this->Slot.P[i].data());
      this->Slot.Stamp[i] = this->Slot.Generation;
    }
    return this->Slot.P[i].data();
  }

private:
  struct Cache
  {
    std::vector<std::array<double, 3>> P;
    std::vector<unsigned> Stamp;
    unsigned Generation = 0;
  };
  static Cache& cache(int slot)
  {
    thread_local Cache caches[2];
    return caches[slot];
  }

  const std::vector<std::array<double, 3>>& Points;
  const Pose& Where;
  bool Identity;
  Cache& Slot;
};

bool triangleBoxesOverlap(const double* const a[3], const double* const b[3])
{
  for (int k = 0; k < 3; ++k)
  {
    const double aMin = std::min({ a[0][k], a[1][k], a[2][k] });
    const double aMax = std::max({ a[0][k], a[1][k], a[2][k] });
    const double bMin = std::min({ b[0][k], b[1][k], b[2][k] });
    const double bMax = std::max({ b[0][k], b[1][k], b[2][k] });
    if (aMax < bMin || bMax < aMin)
    {
      return false;
    }
  }
  return true;
}

/**
 * The geometry shared by the traversals: A's frame relative to B's (M = poseB^-1 poseA), the
 * oriented-box test of an A node against a B node, and the exact triangle test.
 */
struct PairQuery
{
  const CollisionMesh& A;
  const CollisionMesh& B;
  const Pose& PoseA;
  const Pose& PoseB;
  WorldPoints WorldA;
  WorldPoints WorldB;
  double R[3][3];
  double AbsR[3][3];
  double T[3];
  double Delta; // conservative inflation for rounding in the box tests
  std::size_t VolumeTests = 0;
  std::size_t TriangleTests = 0;

  PairQuery(const CollisionMesh& a, const Pose& pa, const CollisionMesh& b, const Pose& pb)
    : A(a)
    , B(b)
    , PoseA(pa)
    , PoseB(pb)
    , WorldA(a.mesh(), pa, 0)
    , WorldB(b.mesh(), pb, 1)
  {
    const Pose m = pb.inverse() * pa;
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        this->R[i][j] = m.R[3 * i + j];
        this->AbsR[i][j] = std::fabs(m.R[3 * i + j]) + 1e-12;
      }
      this->T[i] = m.T[i];
    }
    auto norm = [](const std::array<double, 3>& v)
    { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); };
    const double scale = 1.0 + norm(pa.T) + norm(pb.T) + norm(a.sphere().Center) +
                         a.sphere().Radius + norm(b.sphere().Center) + b.sphere().Radius;
    this->Delta = 1e-9 * scale;
  }

  /** Oriented box of A's node (in B's frame) against B's node box (Ericson's SAT, 15 axes). */
  bool boxes(const BvhNode& na, const BvhNode& nb)
  {
    ++this->VolumeTests;
    const Aabb& ba = na.Box;
    const Aabb& bb = nb.Box;
    const double ca[3] = {
      0.5 * (ba.Min[0] + ba.Max[0]), 0.5 * (ba.Min[1] + ba.Max[1]), 0.5 * (ba.Min[2] + ba.Max[2])
    };
    const double eB[3] = { 0.5 * (ba.Max[0] - ba.Min[0]) + this->Delta,
      0.5 * (ba.Max[1] - ba.Min[1]) + this->Delta,
      0.5 * (ba.Max[2] - ba.Min[2]) + this->Delta };
    const double eA[3] = { 0.5 * (bb.Max[0] - bb.Min[0]) + this->Delta,
      0.5 * (bb.Max[1] - bb.Min[1]) + this->Delta,
      0.5 * (bb.Max[2] - bb.Min[2]) + this->Delta };
    // Reference box "a" is B's node (axis-aligned in B's frame), "b" is A's node.
    double t[3];
    for (int i = 0; i < 3; ++i)
    {
      t[i] = this->R[i][0] * ca[0] + this->R[i][1] * ca[1] + this->R[i][2] * ca[2] + this->T[i] -
             0.5 * (bb.Min[i] + bb.Max[i]);
    }
    const auto& Rm = this->R;
    const auto& AR = this->AbsR;
    for (int i = 0; i < 3; ++i)
    {
      const double rb = eB[0] * AR[i][0] + eB[1] * AR[i][1] + eB[2] * AR[i][2];
      if (std::fabs(t[i]) > eA[i] + rb)
      {
        return false;
      }
    }
    for (int j = 0; j < 3; ++j)
    {
      const double ra = eA[0] * AR[0][j] + eA[1] * AR[1][j] + eA[2] * AR[2][j];
      const double p = t[0] * Rm[0][j] + t[1] * Rm[1][j] + t[2] * Rm[2][j];
      if (std::fabs(p) > ra + eB[j])
      {
        return false;
      }
    }
    // The nine axes A_i x B_j (Ericson 4.4.1).
    for (int i = 0; i < 3; ++i)
    {
      const int i1 = (i + 1) % 3;
      const int i2 = (i + 2) % 3;
      for (int j = 0; j < 3; ++j)
      {
        const int j1 = (j + 1) % 3;
        const int j2 = (j + 2) % 3;
        const double ra = eA[i1] * AR[i2][j] + eA[i2] * AR[i1][j];
        const double rb = eB[j1] * AR[i][j2] + eB[j2] * AR[i][j1];
        if (std::fabs(t[i2] * Rm[i1][j] - t[i1] * Rm[i2][j]) > ra + rb)
        {
          return false;
        }
      }
    }
    return true;
  }

  /** Bounding spheres of the two nodes in B's frame. */
  bool spheres(const BvhNode& na, const BvhNode& nb)
  {
    ++this->VolumeTests;
    const auto& c = na.Sphere.Center;
    double d2 = 0.0;
    for (int i = 0; i < 3; ++i)
    {
      const double x = this->R[i][0] * c[0] + this->R[i][1] * c[1] + this->R[i][2] * c[2] +
                       this->T[i] - nb.Sphere.Center[i];
      d2 += x * x;
    }
    const double r = na.Sphere.Radius + nb.Sphere.Radius + 2.0 * this->Delta;
    return d2 <= r * r * (1.0 + 1e-12);
  }

  void triangleA(int t, const double* p[3])
  {
    const auto& tri = this->A.mesh().Triangles[static_cast<std::size_t>(t)];
    p[0] = this->WorldA(tri[0]);
    p[1] = this->WorldA(tri[1]);
    p[2] = this->WorldA(tri[2]);
  }
  void triangleB(int t, const double* p[3])
  {
    const auto& tri = this->B.mesh().Triangles[static_cast<std::size_t>(t)];
    p[0] = this->WorldB(tri[0]);
    p[1] = this->WorldB(tri[1]);
    p[2] = this->WorldB(tri[2]);
  }

  /** Exact test of the triangles ta of A and tb of B at their poses. */
  bool triangles(int ta, int tb)
  {
    ++this->TriangleTests;
    const double* pa[3];
    const double* pb[3];
    this->triangleA(ta, pa);
    this->triangleB(tb, pb);
    return triangleBoxesOverlap(pa, pb) &&
           cgal::trianglesIntersect(pa[0], pa[1], pa[2], pb[0], pb[1], pb[2]);
  }

  /**
   * Every triangle pair of two leaves through test(ta, tb); appends the hits and returns true
   * at the first one if asked.
   */
  template<class Test>
  bool leaves(const BvhNode& na,
    const BvhNode& nb,
    std::vector<std::pair<int, int>>& hits,
    bool stopAtFirst,
    Test&& test)
  {
    const auto& orderA = this->A.bvh().order();
    const auto& orderB = this->B.bvh().order();
    for (int i = na.First; i < na.First + na.Count; ++i)
    {
      for (int j = nb.First; j < nb.First + nb.Count; ++j)
      {
        const int ta = orderA[static_cast<std::size_t>(i)];
        const int tb = orderB[static_cast<std::size_t>(j)];
        if (test(ta, tb))
        {
          hits.emplace_back(ta, tb);
          if (stopAtFirst)
          {
            return true;
          }
        }
      }
    }
    return false;
  }
  bool leaves(const BvhNode& na,
    const BvhNode& nb,
    std::vector<std::pair<int, int>>& hits,
    bool stopAtFirst)
  {
    return this->leaves(
      na, nb, hits, stopAtFirst, [this](int ta, int tb) { return this->triangles(ta, tb); });
  }

  /** World AABB of a node of mesh at pose (inflated by Delta). */
  Aabb worldBox(const BvhNode& node, const Pose& pose) const
  {
    const auto c = pose.apply(node.Box.center());
    const auto e = node.Box.halfExtent();
    Aabb box;
    for (int i = 0; i < 3; ++i)
    {
      const double r = std::fabs(pose.R[3 * i]) * e[0] + std::fabs(pose.R[3 * i + 1]) * e[1] +
                       std::fabs(pose.R[3 * i + 2]) * e[2] + this->Delta +
                       1e-12 * (e[0] + e[1] + e[2]);
      box.Min[i] = c[i] - r;
      box.Max[i] = c[i] + r;
    }
    return box;
  }

  /**
   * Containment when no triangles meet: A inside B, or B inside A (the container must be
   * closed). With the surfaces apart, one vertex decides; it must lie in the container's box.
   */
  ContactKind containment()
  {
    auto inBox = [](const Aabb& box, const double* p)
    {
      return box.Min[0] <= p[0] && p[0] <= box.Max[0] && box.Min[1] <= p[1] && p[1] <= box.Max[1] &&
             box.Min[2] <= p[2] && p[2] <= box.Max[2];
    };
    if (this->B.closed())
    {
      const Aabb boxB = this->worldBox(this->B.bvh().nodes().front(), this->PoseB);
      const auto& tri =
        this->A.mesh().Triangles[static_cast<std::size_t>(this->A.bvh().order()[0])];
      const double* p = this->WorldA(tri[0]);
      if (inBox(boxB, p) && this->B.contains(this->PoseB, p))
      {
        return ContactKind::FirstInsideSecond;
      }
    }
    if (this->A.closed())
    {
      const Aabb boxA = this->worldBox(this->A.bvh().nodes().front(), this->PoseA);
      const auto& tri =
        this->B.mesh().Triangles[static_cast<std::size_t>(this->B.bvh().order()[0])];
      const double* p = this->WorldB(tri[0]);
      if (inBox(boxA, p) && this->A.contains(this->PoseA, p))
      {
        return ContactKind::SecondInsideFirst;
      }
    }
    return ContactKind::None;
  }
};

/**
 * Depth-first over node pairs of both hierarchies: overlap(na, nb) prunes, leafPair(na, nb)
 * handles two leaves and returns true to stop; the node with the larger sphere is split.
 */
template<class Overlap, class LeafPair>
void traverse(const CollisionMesh& a,
  const CollisionMesh& b,
  Overlap&& overlap,
  LeafPair&& leafPair)
{
  const auto& nodesA = a.bvh().nodes();
  const auto& nodesB = b.bvh().nodes();
  std::vector<std::pair<int, int>> stack;
  stack.reserve(128);
  stack.emplace_back(0, 0);
  while (!stack.empty())
  {
    const auto [ia, ib] = stack.back();
    stack.pop_back();
    const BvhNode& na = nodesA[static_cast<std::size_t>(ia)];
    const BvhNode& nb = nodesB[static_cast<std::size_t>(ib)];
    if (!overlap(na, nb))
    {
      continue;
    }
    if (na.leaf() && nb.leaf())
    {
      if (leafPair(na, nb))
      {
        return;
      }
    }
    else if (nb.leaf() || (!na.leaf() && na.Sphere.Radius > nb.Sphere.Radius))
    {
      stack.emplace_back(na.Right, ib);
      stack.emplace_back(na.Left, ib);
    }
    else
    {
      stack.emplace_back(ia, nb.Right);
      stack.emplace_back(ia, nb.Left);
    }
  }
}

void finish(PairQuery& query, MeshContact& result, const NarrowPhaseOptions& options)
{
  std::sort(result.TrianglePairs.begin(), result.TrianglePairs.end());
  result.Collide = !result.TrianglePairs.empty();
  result.Kind = result.Collide ? ContactKind::Surface : ContactKind::None;
  if (!result.Collide && options.CheckContainment)
  {
    result.Kind = query.containment();
    result.Collide = result.Kind != ContactKind::None;
  }
  if (options.ComputeContacts)
  {
    std::vector<std::array<double, 6>> segments;
    for (const auto& pair : result.TrianglePairs)
    {
      const double* pa[3];
      const double* pb[3];
      query.triangleA(pair.first, pa);
      query.triangleB(pair.second, pb);
      cgal::triangleContact(pa[0], pa[1], pa[2], pb[0], pb[1], pb[2], segments);
    }
    for (const auto& s : segments)
    {
      result.Segments.push_back({ { s[0], s[1], s[2] }, { s[3], s[4], s[5] } });
    }
  }
  result.VolumeTests = query.VolumeTests;
  result.TriangleTests = query.TriangleTests;
}
} // namespace

const char* contactKindName(ContactKind kind)
{
  switch (kind)
  {
    case ContactKind::Surface:
      return "surface";
    case ContactKind::FirstInsideSecond:
      return "first-inside-second";
    case ContactKind::SecondInsideFirst:
      return "second-inside-first";
    case ContactKind::None:
      break;
  }
  return "none";
}

const char* answerName(Answer answer)
{
  switch (answer)
  {
    case Answer::Yes:
      return "yes";
    case Answer::Maybe:
      return "maybe";
    case Answer::No:
      break;
  }
  return "no";
}

MeshContact collide(const CollisionMesh& a,
  const Pose& poseA,
  const CollisionMesh& b,
  const Pose& poseB,
  const NarrowPhaseOptions& options)
{
  MeshContact result;
  PairQuery query(a, poseA, b, poseB);
  traverse(
    a,
    b,
    [&query](const BvhNode& na, const BvhNode& nb) { return query.boxes(na, nb); },
    [&](const BvhNode& na, const BvhNode& nb)
    { return query.leaves(na, nb, result.TrianglePairs, options.StopAtFirst); });
  finish(query, result, options);
  return result;
}

InterruptibleResult collideInterruptible(const CollisionMesh& a,
  const Pose& poseA,
  const CollisionMesh& b,
  const Pose& poseB,
  const RefinementBudget& budget)
{
  InterruptibleResult result;
  PairQuery query(a, poseA, b, poseB);
  const auto& nodesA = a.bvh().nodes();
  const auto& nodesB = b.bvh().nodes();
  auto tests = [&query] { return query.VolumeTests + query.TriangleTests; };
  auto outOfBudget = [&]
  {
    const std::size_t n = tests();
    if (budget.MaxTests != 0 && n >= budget.MaxTests)
    {
      return true;
    }
    return budget.Deadline != std::chrono::steady_clock::time_point::max() &&
           std::chrono::steady_clock::now() >= budget.Deadline;
  };
  auto maybe = [&](std::size_t open)
  {
    result.Result = Answer::Maybe;
    result.OpenPairs = open;
    result.Tests = tests();
    return result;
  };

  // Level 0: the bounding spheres of the whole meshes.
  std::vector<std::pair<int, int>> frontier;
  std::vector<std::pair<int, int>> next;
  if (query.spheres(nodesA.front(), nodesB.front()))
  {
    frontier.emplace_back(0, 0);
  }
  std::vector<std::pair<int, int>> hits;
  int level = 0;
  while (!frontier.empty())
  {
    if (budget.MaxLevel >= 0 && level >= budget.MaxLevel)
    {
      result.Level = level;
      return maybe(frontier.size());
    }
    ++level;
    result.Level = level;
    next.clear();
    for (std::size_t k = 0; k < frontier.size(); ++k)
    {
      if (outOfBudget())
      {
        return maybe(frontier.size() - k + next.size());
      }
      const auto [ia, ib] = frontier[k];
      const BvhNode& na = nodesA[static_cast<std::size_t>(ia)];
      const BvhNode& nb = nodesB[static_cast<std::size_t>(ib)];
      if (na.leaf() && nb.leaf())
      {
        if (query.leaves(na, nb, hits, true))
        {
          result.Result = Answer::Yes;
          result.Tests = tests();
          return result;
        }
        continue;
      }
      const int childrenA[2] = { na.leaf() ? ia : na.Left, na.leaf() ? -1 : na.Right };
      const int childrenB[2] = { nb.leaf() ? ib : nb.Left, nb.leaf() ? -1 : nb.Right };
      for (int ca : childrenA)
      {
        for (int cb : childrenB)
        {
          if (ca < 0 || cb < 0)
          {
            continue;
          }
          const BvhNode& xa = nodesA[static_cast<std::size_t>(ca)];
          const BvhNode& xb = nodesB[static_cast<std::size_t>(cb)];
          if (query.spheres(xa, xb) && query.boxes(xa, xb))
          {
            next.emplace_back(ca, cb);
          }
        }
      }
    }
    frontier.swap(next);
  }
  result.Tests = tests();
  result.Result = query.containment() != ContactKind::None ? Answer::Yes : Answer::No;
  return result;
}

MeshContact collideSwept(const CollisionMesh& a,
  const Pose& poseA,
  const std::array<double, 3>& displacement,
  const CollisionMesh& b,
  const Pose& poseB,
  bool stopAtFirst)
{
  MeshContact result;
  PairQuery query(a, poseA, b, poseB);
  const double* d = displacement.data();
  const double slack = 1e-12 * (std::fabs(d[0]) + std::fabs(d[1]) + std::fabs(d[2]));
  auto sweptBox = [&](const BvhNode& node)
  {
    Aabb box = query.worldBox(node, poseA);
    Aabb end = box;
    for (int k = 0; k < 3; ++k)
    {
      end.Min[k] += d[k];
      end.Max[k] += d[k];
    }
    box.add(end);
    box.inflate(slack);
    return box;
  };
  traverse(
    a,
    b,
    [&](const BvhNode& na, const BvhNode& nb)
    {
      ++query.VolumeTests;
      return sweptBox(na).overlaps(query.worldBox(nb, poseB));
    },
    [&](const BvhNode& na, const BvhNode& nb)
    {
      return query.leaves(na,
        nb,
        result.TrianglePairs,
        stopAtFirst,
        [&](int ta, int tb)
        {
          const double* pa[3];
          const double* pb[3];
          query.triangleA(ta, pa);
          query.triangleB(tb, pb);
          ++query.TriangleTests;
          return cgal::sweptTriangleIntersects(pa[0], pa[1], pa[2], d, pb[0], pb[1], pb[2]);
        });
    });
  NarrowPhaseOptions options;
  options.CheckContainment = false;
  finish(query, result, options);
  return result;
}
} // namespace parallax
