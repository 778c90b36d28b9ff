// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxBSPTree.h"

#include "pxError.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <utility>

namespace parallax
{
namespace
{
using V3 = std::array<double, 3>;
using Plane = std::array<double, 4>;

double eval(const Plane& p, const V3& v)
{
  return p[0] * v[0] + p[1] * v[1] + p[2] * v[2] + p[3];
}

enum Side : int
{
  OnPlane = 0,
  FrontSide = 1,
  BackSide = 2,
  Spanning = 3
};

struct WorkItem
{
  std::int32_t Node;
  int Level;
  std::vector<std::uint32_t> Fragments;
};
} // namespace

void BSPTree::build(const TriangleMesh& mesh, const Options& options)
{
  this->Nodes.clear();
  this->Fragments.clear();
  this->Vertices.clear();
  this->NodeFragments.clear();
  this->SplitPolygons = 0;
  this->Depth = 0;
  this->InputPolygons = static_cast<std::int64_t>(mesh.numberOfTriangles());
  if (options.Candidates < 1 || options.ScoreSample < 1 || !(options.SplitWeight >= 0) ||
      !(options.Tolerance >= 0) || options.ExhaustiveBelow < 0)
  {
    throw Error("BSP tree", "candidates and score sample must be >= 1, weight and tolerance >= 0");
  }
  const std::size_t np = mesh.numberOfPoints();
  double lo[3] = { std::numeric_limits<double>::max(),
    std::numeric_limits<double>::max(),
    std::numeric_limits<double>::max() };
  double hi[3] = { -lo[0], -lo[1], -lo[2] };
  for (std::size_t i = 0; i < np; ++i)
  {
    for (std::size_t a = 0; a < 3; ++a)
    {
      const double v = mesh.Points[3 * i + a];
      if (!std::isfinite(v))
      {
        throw Error("BSP tree", "point " + std::to_string(i) + " is not finite");
      }
      lo[a] = std::min(lo[a], v);
      hi[a] = std::max(hi[a], v);
    }
  }
  const double diagonal =
    np == 0 ? 1.0
            : std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                        (hi[2] - lo[2]) * (hi[2] - lo[2]));
  const double tol = options.Tolerance * (diagonal > 0 ? diagonal : 1.0);

  // Input triangles become fragments; degenerate ones (no plane) are dropped.
  std::vector<Plane> planes; // per fragment: its supporting plane
  std::vector<std::uint32_t> all;
  this->Vertices.reserve(3 * mesh.numberOfTriangles());
  for (std::size_t t = 0; t < mesh.numberOfTriangles(); ++t)
  {
    V3 v[3];
    for (std::size_t k = 0; k < 3; ++k)
    {
      const auto id = mesh.Triangles[3 * t + k];
      if (id < 0 || static_cast<std::size_t>(id) >= np)
      {
        throw Error("BSP tree", "triangle " + std::to_string(t) + " has a bad point index");
      }
      const std::size_t i = 3 * static_cast<std::size_t>(id);
      v[k] = { mesh.Points[i], mesh.Points[i + 1], mesh.Points[i + 2] };
    }
    const V3 e1{ v[1][0] - v[0][0], v[1][1] - v[0][1], v[1][2] - v[0][2] };
    const V3 e2{ v[2][0] - v[0][0], v[2][1] - v[0][1], v[2][2] - v[0][2] };
    V3 n{
      e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]
    };
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!(len > 0))
    {
      continue;
    }
    n = { n[0] / len, n[1] / len, n[2] / len };
    Fragment f;
    f.First = static_cast<std::uint32_t>(this->Vertices.size());
    f.Count = 3;
    f.Source = static_cast<std::int64_t>(t);
    this->Vertices.insert(this->Vertices.end(), { v[0], v[1], v[2] });
    all.push_back(static_cast<std::uint32_t>(this->Fragments.size()));
    this->Fragments.push_back(f);
    planes.push_back({ n[0], n[1], n[2], -(n[0] * v[0][0] + n[1] * v[0][1] + n[2] * v[0][2]) });
  }
  if (all.empty())
  {
    return;
  }
  std::vector<std::uint8_t> wasSplit(mesh.numberOfTriangles(), 0);
  std::mt19937 rng(options.Seed);

  auto classify = [&](const Plane& p, std::uint32_t frag)
  {
    const Fragment& f = this->Fragments[frag];
    int side = OnPlane;
    for (std::uint32_t k = 0; k < f.Count; ++k)
    {
      const double s = eval(p, this->Vertices[f.First + k]);
      if (s > tol)
      {
        side |= FrontSide;
      }
      else if (s < -tol)
      {
        side |= BackSide;
      }
    }
    return side;
  };

  std::vector<WorkItem> work;
  this->Nodes.emplace_back();
  work.push_back({ 0, 1, std::move(all) });
  std::vector<std::uint32_t> sample;
  std::vector<double> tmp;
  std::vector<V3> frontPoly;
  std::vector<V3> backPoly;
  while (!work.empty())
  {
    WorkItem item = std::move(work.back());
    work.pop_back();
    this->Depth = std::max(this->Depth, item.Level);
    std::vector<std::uint32_t>& list = item.Fragments;
    const std::size_t m = list.size();

    // The fragments the score is evaluated on.
    sample.clear();
    const auto sampleSize = static_cast<std::size_t>(std::max<double>(
      options.ScoreSample, options.SampleGrowth * std::sqrt(static_cast<double>(m))));
    if (m <= sampleSize)
    {
      sample = list;
    }
    else
    {
      std::uniform_int_distribution<std::size_t> pick(0, m - 1);
      for (std::size_t s = 0; s < sampleSize; ++s)
      {
        sample.push_back(list[pick(rng)]);
      }
    }
    auto score = [&](const Plane& p, std::size_t& front, std::size_t& back)
    {
      std::size_t span = 0;
      front = back = 0;
      for (std::uint32_t f : sample)
      {
        const int side = classify(p, f);
        span += side == Spanning;
        front += side == FrontSide;
        back += side == BackSide;
      }
      return options.SplitWeight * static_cast<double>(span) +
             std::abs(static_cast<double>(front) - static_cast<double>(back));
    };

    // Polygon-plane candidates.
    Plane bestPlane = planes[list[0]];
    double bestScore = std::numeric_limits<double>::max();
    bool bestFree = false;
    double candidates = options.Candidates;
    if (options.CandidateGrowth > 0 && m > static_cast<std::size_t>(options.ScoreSample))
    {
      candidates += options.CandidateGrowth *
                    std::log2(static_cast<double>(m) / std::max(1, options.ScoreSample));
    }
    const std::size_t tries = m <= static_cast<std::size_t>(std::max(0, options.ExhaustiveBelow))
                                ? m
                                : std::min<std::size_t>(m, static_cast<std::size_t>(candidates));
    std::uniform_int_distribution<std::size_t> pickCandidate(0, m - 1);
    for (std::size_t c = 0; c < tries; ++c)
    {
      const std::uint32_t f = tries == m ? list[c] : list[pickCandidate(rng)];
      std::size_t front = 0;
      std::size_t back = 0;
      const double s = score(planes[f], front, back);
      if (s < bestScore)
      {
        bestScore = s;
        bestPlane = planes[f];
      }
    }
    // Free axis-aligned planes at the 35 %, 50 % and 65 % quantiles of the sampled vertices'
    // coordinates (planes through vertices cut fewer polygons of structured meshes).
    if (options.FreePlanes && m > 2)
    {
      for (std::size_t a = 0; a < 3; ++a)
      {
        tmp.clear();
        for (std::uint32_t f : sample)
        {
          const Fragment& fr = this->Fragments[f];
          for (std::uint32_t k = 0; k < fr.Count; ++k)
          {
            tmp.push_back(this->Vertices[fr.First + k][a]);
          }
        }
        for (double quantile : { 0.5, 0.35, 0.65 })
        {
          const auto at =
            static_cast<std::ptrdiff_t>(quantile * static_cast<double>(tmp.size() - 1));
          std::nth_element(tmp.begin(), tmp.begin() + at, tmp.end());
          Plane p{ 0, 0, 0, -tmp[static_cast<std::size_t>(at)] };
          p[a] = 1;
          std::size_t front = 0;
          std::size_t back = 0;
          const double s = score(p, front, back);
          if (s < bestScore && front > 0 && back > 0)
          {
            bestScore = s;
            bestPlane = p;
            bestFree = true;
          }
        }
      }
    }

    // Partition (and split) every fragment of the list.
    auto partition = [&](const Plane& p,
                       std::vector<std::uint32_t>& on,
                       std::vector<std::uint32_t>& fr,
                       std::vector<std::uint32_t>& bk)
    {
      on.clear();
      fr.clear();
      bk.clear();
      for (std::uint32_t f : list)
      {
        const int side = classify(p, f);
        if (side == OnPlane)
        {
          on.push_back(f);
        }
        else if (side == FrontSide)
        {
          fr.push_back(f);
        }
        else if (side == BackSide)
        {
          bk.push_back(f);
        }
        else
        {
          const Fragment whole = this->Fragments[f];
          frontPoly.clear();
          backPoly.clear();
          for (std::uint32_t k = 0; k < whole.Count; ++k)
          {
            const V3 a = this->Vertices[whole.First + k];
            const V3 b = this->Vertices[whole.First + (k + 1) % whole.Count];
            const double sa = eval(p, a);
            const double sb = eval(p, b);
            const int ca = sa > tol ? FrontSide : (sa < -tol ? BackSide : OnPlane);
            const int cb = sb > tol ? FrontSide : (sb < -tol ? BackSide : OnPlane);
            if (ca != BackSide)
            {
              frontPoly.push_back(a);
            }
            if (ca != FrontSide)
            {
              backPoly.push_back(a);
            }
            if ((ca == FrontSide && cb == BackSide) || (ca == BackSide && cb == FrontSide))
            {
              const double t = sa / (sa - sb);
              const V3 x{
                a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])
              };
              frontPoly.push_back(x);
              backPoly.push_back(x);
            }
          }
          wasSplit[static_cast<std::size_t>(whole.Source)] = 1;
          auto add = [&](const std::vector<V3>& poly, std::vector<std::uint32_t>& into)
          {
            if (poly.size() < 3)
            {
              return;
            }
            Fragment piece;
            piece.First = static_cast<std::uint32_t>(this->Vertices.size());
            piece.Count = static_cast<std::uint32_t>(poly.size());
            piece.Source = whole.Source;
            this->Vertices.insert(this->Vertices.end(), poly.begin(), poly.end());
            into.push_back(static_cast<std::uint32_t>(this->Fragments.size()));
            this->Fragments.push_back(piece);
            const Plane supporting = planes[f];
            planes.push_back(supporting);
          };
          add(frontPoly, fr);
          add(backPoly, bk);
        }
      }
    };
    std::vector<std::uint32_t> on;
    std::vector<std::uint32_t> frontList;
    std::vector<std::uint32_t> backList;
    partition(bestPlane, on, frontList, backList);
    if (bestFree && (frontList.empty() || backList.empty()) && on.empty())
    {
      // The free plane made no progress on the whole list: fall back to a polygon's plane.
      frontList.insert(frontList.end(), backList.begin(), backList.end());
      list.swap(frontList);
      bestPlane = planes[list[0]];
      bestFree = false;
      partition(bestPlane, on, frontList, backList);
    }
    Node& node = this->Nodes[static_cast<std::size_t>(item.Node)];
    node.Plane = bestPlane;
    node.FreePlane = bestFree;
    node.First = static_cast<std::uint32_t>(this->NodeFragments.size());
    node.Count = static_cast<std::uint32_t>(on.size());
    this->NodeFragments.insert(this->NodeFragments.end(), on.begin(), on.end());
    std::vector<std::uint32_t>().swap(list);
    if (!frontList.empty())
    {
      const auto id = static_cast<std::int32_t>(this->Nodes.size());
      this->Nodes[static_cast<std::size_t>(item.Node)].Front = id;
      this->Nodes.emplace_back();
      work.push_back({ id, item.Level + 1, std::move(frontList) });
    }
    if (!backList.empty())
    {
      const auto id = static_cast<std::int32_t>(this->Nodes.size());
      this->Nodes[static_cast<std::size_t>(item.Node)].Back = id;
      this->Nodes.emplace_back();
      work.push_back({ id, item.Level + 1, std::move(backList) });
    }
  }
  this->SplitPolygons = std::count(wasSplit.begin(), wasSplit.end(), std::uint8_t(1));
}

void BSPTree::backToFront(const double eye[3], std::vector<std::uint32_t>& order) const
{
  order.clear();
  if (this->Nodes.empty())
  {
    return;
  }
  order.reserve(this->NodeFragments.size());
  const V3 e{ eye[0], eye[1], eye[2] };
  std::vector<std::pair<std::int32_t, bool>> stack;
  stack.emplace_back(0, false);
  while (!stack.empty())
  {
    const auto [id, emit] = stack.back();
    stack.pop_back();
    const Node& n = this->Nodes[static_cast<std::size_t>(id)];
    const bool eyeInFront = eval(n.Plane, e) >= 0;
    const std::int32_t nearSide = eyeInFront ? n.Front : n.Back;
    const std::int32_t farSide = eyeInFront ? n.Back : n.Front;
    if (!emit)
    {
      stack.emplace_back(id, true);
      if (farSide >= 0)
      {
        stack.emplace_back(farSide, false);
      }
      continue;
    }
    order.insert(order.end(),
      this->NodeFragments.begin() + n.First,
      this->NodeFragments.begin() + n.First + n.Count);
    if (nearSide >= 0)
    {
      stack.emplace_back(nearSide, false);
    }
  }
}
} // namespace parallax
