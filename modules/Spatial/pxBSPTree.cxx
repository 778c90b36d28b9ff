// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxBSPTree.h"

#include "pxBSPPowerWeights.h"

#include "pxError.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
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

/**
 * Sorts v ascending and applies the same permutation to carry (when not null; scratch: work
 * space): insertion sort for small arrays (48 values; 256 without carry, used for the nearly
 * sorted los of the sweeps), else a radix sort on the values rounded to float
 * (4 passes of 8 bits, passes in which all keys share the byte skipped) followed by an
 * insertion sort that fixes the order among equal float keys (few moves: the array is then
 * nearly sorted). Fewer mispredicted branches than std::sort.
 */
struct SortScratch
{
  std::vector<double> Values;
  std::vector<double> Carry;
  std::vector<std::uint32_t> Keys;
  std::vector<std::uint32_t> KeyScratch;
};

template<bool Carry>
void sortValues(std::vector<double>& v, std::vector<double>* carry, SortScratch& scratch)
{
  const std::size_t n = v.size();
  // Nearly sorted input (the los in the order of the his) sorts faster by insertion alone up
  // to a few hundred values (on the whole turbine blade 8 % of the build).
  if (n > (Carry ? std::size_t(48) : std::size_t(256)))
  {
    auto& keys = scratch.Keys;
    auto& keyScratch = scratch.KeyScratch;
    keys.resize(n);
    keyScratch.resize(n);
    scratch.Values.resize(n);
    scratch.Carry.resize(n);
    for (std::size_t k = 0; k < n; ++k)
    {
      const float f = static_cast<float>(v[k]);
      std::uint32_t bits;
      std::memcpy(&bits, &f, sizeof bits);
      keys[k] = (bits & 0x80000000u) ? ~bits : (bits | 0x80000000u);
    }
    for (int shift = 0; shift < 32; shift += 8)
    {
      std::size_t count[257] = {};
      for (std::size_t k = 0; k < n; ++k)
      {
        ++count[((keys[k] >> shift) & 0xffu) + 1];
      }
      if (count[((keys[0] >> shift) & 0xffu) + 1] == n)
      {
        continue;
      }
      for (std::size_t b = 1; b < 257; ++b)
      {
        count[b] += count[b - 1];
      }
      for (std::size_t k = 0; k < n; ++k)
      {
        const std::size_t at = count[(keys[k] >> shift) & 0xffu]++;
        keyScratch[at] = keys[k];
        scratch.Values[at] = v[k];
        if (Carry)
        {
          scratch.Carry[at] = (*carry)[k];
        }
      }
      keys.swap(keyScratch);
      v.swap(scratch.Values);
      if (Carry)
      {
        carry->swap(scratch.Carry);
      }
    }
  }
  for (std::size_t k = 1; k < n; ++k)
  {
    const double x = v[k];
    const double c = Carry ? (*carry)[k] : 0.0;
    std::size_t l = k;
    for (; l > 0 && v[l - 1] > x; --l)
    {
      v[l] = v[l - 1];
      if (Carry)
      {
        (*carry)[l] = (*carry)[l - 1];
      }
    }
    v[l] = x;
    if (Carry)
    {
      (*carry)[l] = c;
    }
  }
}

/** Power leaves: lists of more fragments are sorted along an axis for the ball queries. */
constexpr std::size_t PowerSortAbove = 64;
/** Power leaves: verification passes over the list before a fragment counts as failed. */
constexpr int PowerPasses = 8;

/** Children of at most this many fragments of a peel are tested for peels in full. */
constexpr std::size_t PeelTestBelow = 1024;

struct WorkItem
{
  std::int32_t Node;
  int Level;
  std::vector<std::uint32_t> Fragments;
  /**
   * Peels: fragments of Fragments whose planes have all the others on one side or on the
   * plane (within the tolerance; verified on an ancestor's list, of which Fragments is that
   * list less fragments in an ancestor's plane), so each is the plane of a node without a
   * split and without a search (see PeelChains).
   */
  std::vector<std::uint32_t> Peels;
};
} // namespace

void BSPTree::build(const TriangleMesh& mesh, const Options& options)
{
  this->Nodes.clear();
  this->Fragments.clear();
  this->Vertices.clear();
  this->NodeFragments.clear();
  this->ClusterPlanes.clear();
  this->Clusters = 0;
  this->ClusterFragments = 0;
  this->PowerLeaves = 0;
  this->PowerFragments = 0;
  this->LocalFeasibleBefore = 0;
  this->LocalFeasibleAfter = 0;
  this->WeightSeconds = 0;
  this->SplitPolygons = 0;
  this->Depth = 0;
  this->InputPolygons = static_cast<std::int64_t>(mesh.numberOfTriangles());
  if (options.Candidates < 1 || options.ScoreSample < 1 || !(options.SplitWeight >= 0) ||
      !(options.Tolerance >= 0) || options.ExhaustiveBelow < 0 || options.ClusterBelow < 0 ||
      options.SeparatorBelow < 0 || options.SeparatorSplits < 0 || options.SeparatorSplits > 2 ||
      options.SeparatorSettleBelow < 0 || !(options.SeparatorFreeBias >= 0) ||
      options.PowerBelow < 0 || !(options.PowerReach > 0) || !std::isfinite(options.PowerReach) ||
      options.PowerWeightSweeps < 0 || !(options.PowerWeightBound >= 0) ||
      !std::isfinite(options.PowerWeightBound) || options.PowerWeightRing < 0 ||
      options.PowerWeightRing > 2)
  {
    throw Error("BSP tree",
      "candidates and score sample must be >= 1, weight, tolerance, separator bias and "
      "settle size >= 0, separator splits 0 to 2, power leaf size >= 0, reach > 0, power "
      "weight sweeps and bound >= 0 and power weight ring 0 to 2");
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
  // Per fragment: a bounding sphere (centre, radius), so most classifications take one plane
  // evaluation instead of one per vertex (the planes' normals are unit vectors).
  std::vector<std::array<double, 4>> spheres;
  // Per fragment: its bounding box (x min, x max, y min, ...): the sweeps along the axes.
  std::vector<std::array<double, 6>> boxes;
  auto addSphere = [&](std::uint32_t first, std::uint32_t count)
  {
    V3 c{ 0, 0, 0 };
    for (std::uint32_t k = 0; k < count; ++k)
    {
      for (std::size_t a = 0; a < 3; ++a)
      {
        c[a] += this->Vertices[first + k][a] / static_cast<double>(count);
      }
    }
    double r2 = 0;
    for (std::uint32_t k = 0; k < count; ++k)
    {
      const V3& v = this->Vertices[first + k];
      r2 = std::max(r2,
        (v[0] - c[0]) * (v[0] - c[0]) + (v[1] - c[1]) * (v[1] - c[1]) +
          (v[2] - c[2]) * (v[2] - c[2]));
    }
    // Inflated against rounding: the test below must never claim a side wrongly.
    spheres.push_back({ c[0], c[1], c[2], std::sqrt(r2) * (1 + 1e-9) + 1e-300 });
    std::array<double, 6> box{ { c[0], c[0], c[1], c[1], c[2], c[2] } };
    for (std::uint32_t k = 0; k < count; ++k)
    {
      const V3& v = this->Vertices[first + k];
      for (std::size_t a = 0; a < 3; ++a)
      {
        box[2 * a] = std::min(box[2 * a], v[a]);
        box[2 * a + 1] = std::max(box[2 * a + 1], v[a]);
      }
    }
    boxes.push_back(box);
  };
  std::vector<std::uint32_t> all;
  // Power weights (see Options::PowerWeightSweeps): one per mesh point, none without.
  std::vector<double> weights;
  if (options.PowerBelow > 0 && options.PowerWeightSweeps > 0)
  {
    const auto started = std::chrono::steady_clock::now();
    bspPowerWeights(
      mesh, options, tol, weights, this->LocalFeasibleBefore, this->LocalFeasibleAfter);
    this->WeightSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  }
  // Per input triangle: the centre and the squared radius (possibly negative) of the circle in
  // its plane in which its corners have the power of their weight (without weights: the
  // circumcircle), the circumradius (the scale of PowerReach and of the tolerance) and the
  // largest weight of its corners (the largest power of any of its points: the power leaves'
  // balls).
  std::vector<std::array<double, 6>> circles(mesh.numberOfTriangles(), { 0, 0, 0, 0, 0, 0 });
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
    {
      // The circumcircle (its radius: the scale of PowerReach and of the tolerance), then with
      // power weights the weighted circle.
      auto& circle = circles[t];
      std::array<double, 3> centre{};
      double r2 = 0;
      const double none[3] = { 0, 0, 0 };
      bspWeightedCircle(v, none, centre, r2);
      circle[4] = std::sqrt(r2);
      double wk[3] = { 0, 0, 0 };
      if (!weights.empty())
      {
        for (std::size_t k = 0; k < 3; ++k)
        {
          wk[k] = weights[static_cast<std::size_t>(mesh.Triangles[3 * t + k])];
        }
        bspWeightedCircle(v, wk, centre, r2);
      }
      circle[0] = centre[0];
      circle[1] = centre[1];
      circle[2] = centre[2];
      circle[3] = r2;
      circle[5] = std::max(wk[0], std::max(wk[1], wk[2]));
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
    addSphere(f.First, f.Count);
  }
  if (all.empty())
  {
    return;
  }
  std::vector<std::uint8_t> wasSplit(mesh.numberOfTriangles(), 0);
  std::mt19937 rng(options.Seed);

  const double margin = tol + 1e-12 * (diagonal > 0 ? diagonal : 1.0);
  auto classify = [&](const Plane& p, std::uint32_t frag)
  {
    const auto& sphere = spheres[frag];
    const double centre = p[0] * sphere[0] + p[1] * sphere[1] + p[2] * sphere[2] + p[3];
    if (centre > sphere[3] + margin)
    {
      return static_cast<int>(FrontSide);
    }
    if (centre < -(sphere[3] + margin))
    {
      return static_cast<int>(BackSide);
    }
    const Fragment& f = this->Fragments[frag];
    int side = OnPlane;
    // Without branches: the sides of a polygon near the plane are hard to predict.
    for (std::uint32_t k = 0; k < f.Count; ++k)
    {
      const double s = eval(p, this->Vertices[f.First + k]);
      side |= static_cast<int>(s > tol) | (static_cast<int>(s < -tol) << 1);
    }
    return side;
  };

  // Convex position: every fragment of list has all the others on one side of its plane (within
  // the tolerance); inner receives the planes oriented with the others on the positive side.
  // The bounding spheres of the list, as structure of arrays for the O(m^2) loop below.
  std::vector<double> clusterX;
  std::vector<double> clusterY;
  std::vector<double> clusterZ;
  std::vector<double> clusterR;
  std::vector<std::uint32_t> clusterUnsure;
  // The arrays above for list (the radii grown by the margin).
  auto loadSpheres = [&](const std::vector<std::uint32_t>& list)
  {
    const std::size_t n = list.size();
    clusterX.resize(n);
    clusterY.resize(n);
    clusterZ.resize(n);
    clusterR.resize(n);
    for (std::size_t k = 0; k < n; ++k)
    {
      const auto& sphere = spheres[list[k]];
      clusterX[k] = sphere[0];
      clusterY[k] = sphere[1];
      clusterZ[k] = sphere[2];
      clusterR[k] = sphere[3] + margin;
    }
  };
  auto convexCluster = [&](const std::vector<std::uint32_t>& list, std::vector<Plane>& inner)
  {
    inner.clear();
    const std::size_t n = list.size();
    clusterUnsure.resize(n + 1);
    loadSpheres(list);
    for (std::size_t a = 0; a < n; ++a)
    {
      const Plane& p = planes[list[a]];
      // First the spheres: those entirely beyond the tolerance on one side (the same test as
      // in classify()); the others' vertices after, only when the spheres show no side yet
      // on which both are.
      bool front = false;
      bool back = false;
      std::size_t unsure = 0;
      for (std::size_t b = 0; b < n; ++b)
      {
        const double d = p[0] * clusterX[b] + p[1] * clusterY[b] + p[2] * clusterZ[b] + p[3];
        const bool f = d > clusterR[b];
        const bool k = d < -clusterR[b];
        front |= f;
        back |= k;
        clusterUnsure[unsure] = static_cast<std::uint32_t>(b);
        unsure += !f && !k && b != a;
      }
      if (front && back)
      {
        return false;
      }
      for (std::size_t u = 0; u < unsure; ++u)
      {
        const Fragment& fr = this->Fragments[list[clusterUnsure[u]]];
        for (std::uint32_t k = 0; k < fr.Count; ++k)
        {
          const double d = eval(p, this->Vertices[fr.First + k]);
          front |= d > tol;
          back |= d < -tol;
        }
        if (front && back)
        {
          return false;
        }
      }
      inner.push_back(back ? Plane{ -p[0], -p[1], -p[2], -p[3] } : p);
    }
    return true;
  };
  std::vector<Plane> inner;

  // Power leaves (see Options::PowerBelow): every fragment t of list gets a ball through its
  // source triangle's corners (with power weights: in which the corners have the power of
  // their weight; c0 and r0^2, possibly negative, are then those of the weighted circle in
  // circles, and everything below holds as it stands), centre c0 + s n (c0 the circumcentre,
  // n the unit normal, |s| at most PowerReach circumradii), such that for every vertex v of every
  // other fragment g power_t(v) = |v - c0|^2 - r0^2 - 2 s (v - c0) . n >= |v - c_g|^2 - r_g^2 (the
  // power of v with respect to g's circumcircle; v lies in g's plane, so that is its power with
  // respect to g's ball whatever g's s). Then power_t - power_g (affine) is >= 0 on g, so every
  // fragment lies in its own power cell. Each vertex bounds s on one side: one interval per
  // fragment, independent of the others' choice (s: a point of the interval near 0, a small
  // ball, away from the interval's ends). The property is hereditary: in a subset of the list (a
  // descendant node) the same s still works, and so it does for the pieces of a split fragment
  // (power_t - power_g is affine on g, so >= 0 on its pieces) and for a piece's own ball (its
  // source's). So each fragment is tested until it passes once (powerState 1, powerS its s); those
  // that failed (2) are tested first in the descendants, and fail again unless a split separated
  // them from their conflicts. A failed fragment keeps the two fragments whose vertices
  // emptied its interval (powerBinding): while both are still in its node (fragmentNode) it
  // fails again without a test.
  std::vector<std::uint8_t> powerState(this->Fragments.size(), 0);
  std::vector<double> powerS(this->Fragments.size(), 0.0);
  std::vector<std::array<std::uint32_t, 2>> powerBinding(this->Fragments.size());
  std::vector<std::int32_t> fragmentNode(this->Fragments.size(), 0);
  std::vector<std::uint32_t> powerOrder;
  std::vector<std::uint32_t> powerAxisOrder;
  std::vector<double> powerAxisKey;
  std::vector<std::uint32_t> powerRank;
  auto powerCluster =
    [&](const std::vector<std::uint32_t>& list, std::int32_t node, std::vector<Plane>& keys)
  {
    const std::size_t n = list.size();
    for (std::uint32_t f : list)
    {
      const auto& binding = powerBinding[f];
      if (powerState[f] == 2 && fragmentNode[binding[0]] == node &&
          fragmentNode[binding[1]] == node)
      {
        return false;
      }
    }
    powerOrder.clear();
    for (std::uint8_t state : { std::uint8_t(2), std::uint8_t(0) })
    {
      for (std::size_t k = 0; k < n; ++k)
      {
        if (powerState[list[k]] == state)
        {
          powerOrder.push_back(static_cast<std::uint32_t>(k));
        }
      }
    }
    // Positions: the list's order, or for larger lists the order of the bounding spheres'
    // centres along the axis of their largest extent (then a ball's candidates are a range).
    const bool alongAxis = n > PowerSortAbove && !powerOrder.empty();
    std::size_t axis = 0;
    double axisReach = 0;
    // The largest power any point of a fragment of the list has with respect to its own circle
    // (its source's largest corner weight, the power being convex on the triangle; 0 without
    // weights: inside the circumcircle).
    double listWeight = 0;
    if (!powerOrder.empty())
    {
      loadSpheres(list);
      for (const std::uint32_t f : list)
      {
        listWeight =
          std::max(listWeight, circles[static_cast<std::size_t>(this->Fragments[f].Source)][5]);
      }
    }
    const std::array<const std::vector<double>*, 3> centres{ { &clusterX, &clusterY, &clusterZ } };
    if (alongAxis)
    {
      double extent = -1;
      for (std::size_t c = 0; c < 3; ++c)
      {
        const auto [least, most] = std::minmax_element(centres[c]->begin(), centres[c]->end());
        if (*most - *least > extent)
        {
          extent = *most - *least;
          axis = c;
        }
      }
      const double* axisCoordinate = centres[axis]->data();
      powerAxisOrder.resize(n);
      for (std::size_t k = 0; k < n; ++k)
      {
        powerAxisOrder[k] = static_cast<std::uint32_t>(k);
      }
      std::sort(powerAxisOrder.begin(),
        powerAxisOrder.end(),
        [&](std::uint32_t x, std::uint32_t y) { return axisCoordinate[x] < axisCoordinate[y]; });
      powerAxisKey.resize(n);
      powerRank.resize(n);
      for (std::size_t k = 0; k < n; ++k)
      {
        powerAxisKey[k] = axisCoordinate[powerAxisOrder[k]];
        powerRank[powerAxisOrder[k]] = static_cast<std::uint32_t>(k);
      }
      axisReach = *std::max_element(clusterR.begin(), clusterR.end());
    }
    auto at = [&](std::size_t position)
    { return alongAxis ? static_cast<std::size_t>(powerAxisOrder[position]) : position; };
    for (const std::size_t a : powerOrder)
    {
      const std::uint32_t t = list[a];
      const auto& circle = circles[static_cast<std::size_t>(this->Fragments[t].Source)];
      const Plane& p = planes[t];
      const double r0 = circle[4];
      const double reach = options.PowerReach * r0;
      // Slack in units of power (length^2): a vertex within the tolerance of the smallest
      // ball (power 2 margin r0; in a larger ball the same power is a shallower depth).
      const double slackTol = 2 * margin * r0;
      double sLo = -reach;
      double sHi = reach;
      std::uint32_t loSetter = t; // the fragments whose vertices set the ends (t: the reach)
      std::uint32_t hiSetter = t;
      bool feasible = true;
      // The constraint of vertex v of fragment g: 2 s h <= slack (h its height over t's
      // plane); narrows [sLo, sHi] (returns false when the interval becomes empty).
      auto constrain = [&](std::size_t b, double sTest, bool& violated)
      {
        const Fragment& g = this->Fragments[list[b]];
        const auto& other = circles[static_cast<std::size_t>(g.Source)];
        for (std::uint32_t k = 0; k < g.Count; ++k)
        {
          const V3& v = this->Vertices[g.First + k];
          const double vx = v[0] - circle[0];
          const double vy = v[1] - circle[1];
          const double vz = v[2] - circle[2];
          const double h = p[0] * vx + p[1] * vy + p[2] * vz;
          const double wx = v[0] - other[0];
          const double wy = v[1] - other[1];
          const double wz = v[2] - other[2];
          const double slack = (vx * vx + vy * vy + vz * vz - circle[3]) -
                               (wx * wx + wy * wy + wz * wz - other[3]) + slackTol;
          // Only a vertex exactly in the plane is free of s: within the tolerance, 2 s h still
          // counts for the large s of a nearly flat ball (up to 0.1 in power with s = 3000 r0
          // where |h| <= tol was taken as 0).
          if (h == 0)
          {
            if (slack < 0)
            {
              loSetter = hiSetter = list[b];
              return false; // inside every ball
            }
            continue;
          }
          if (slack - 2 * sTest * h >= 0)
          {
            continue; // satisfied by the s being tested (all s of the interval: sTest NaN)
          }
          violated = true;
          const double bound = slack / (2 * h);
          if (h > 0 && bound < sHi)
          {
            sHi = bound;
            hiSetter = list[b];
          }
          else if (h < 0 && bound > sLo)
          {
            sLo = bound;
            loSetter = list[b];
          }
          if (sLo > sHi)
          {
            return false;
          }
        }
        return true;
      };
      // An s of the interval with a small ball (close to 0, the circumsphere, but away from
      // the interval's ends; first 0), verified against the others: a fragment whose bounding
      // sphere does not reach into that ball satisfies it (cheap); one that does narrows the
      // interval, and the pass is repeated with the new s.
      const std::size_t position = alongAxis ? powerRank[a] : a;
      double sTest = 0;
      auto chooseS = [&]()
      {
        const double c = std::min(std::max(0.0, sLo), sHi);
        const double w = r0 + std::abs(c);
        sTest = 0.5 * (std::max(sLo, c - w) + std::min(sHi, c + w));
      };
      bool changed = true;
      for (int pass = 0; feasible && changed; ++pass)
      {
        if (pass == PowerPasses)
        {
          // Not settled: every constraint in full (the interval is then exact).
          for (std::size_t w = 0; w < n && feasible; ++w)
          {
            bool violated = false;
            feasible =
              w == position || constrain(at(w), std::numeric_limits<double>::quiet_NaN(), violated);
          }
          break;
        }
        changed = false;
        chooseS();
        // A fragment's points have at most the power listWeight with respect to their own
        // circle: a bounding sphere outside the ball of power listWeight about the centre
        // (radius rTest; none when negative) satisfies the constraints.
        double wTest = circle[3] + sTest * sTest + listWeight;
        double rTest = std::sqrt(std::max(0.0, wTest));
        std::size_t first = 0;
        std::size_t last = n;
        if (alongAxis)
        {
          // The spheres that can reach into the ball (centre c0 + s n, radius r(s)).
          const double centre = circle[axis] + sTest * p[axis];
          first = static_cast<std::size_t>(
            std::lower_bound(powerAxisKey.begin(), powerAxisKey.end(), centre - rTest - axisReach) -
            powerAxisKey.begin());
          last = static_cast<std::size_t>(
            std::upper_bound(powerAxisKey.begin(), powerAxisKey.end(), centre + rTest + axisReach) -
            powerAxisKey.begin());
        }
        for (std::size_t w = first; w < last && feasible; ++w)
        {
          if (w == position)
          {
            continue;
          }
          const std::size_t b = at(w);
          const double ux = clusterX[b] - circle[0];
          const double uy = clusterY[b] - circle[1];
          const double uz = clusterZ[b] - circle[2];
          const double rb = clusterR[b];
          // |u - s n|^2 - r(s)^2 = |u|^2 - r0^2 - 2 s u . n; apart iff that is
          // >= 2 rTest rb + rb^2 + listWeight (rTest^2 = r(s)^2 + listWeight).
          if (wTest <= 0 || ux * ux + uy * uy + uz * uz - circle[3] -
                                2 * sTest * (p[0] * ux + p[1] * uy + p[2] * uz) >=
                              rb * (2 * rTest + rb) + listWeight)
          {
            continue;
          }
          bool violated = false;
          feasible = constrain(b, sTest, violated);
          if (violated && feasible)
          {
            changed = true;
            chooseS();
            wTest = circle[3] + sTest * sTest + listWeight;
            rTest = std::sqrt(std::max(0.0, wTest));
          }
        }
      }
      if (feasible)
      {
        chooseS();
      }
      if (!feasible)
      {
        powerState[t] = 2;
        powerBinding[t] = { { loSetter == t ? hiSetter : loSetter,
          hiSetter == t ? loSetter : hiSetter } };
        return false;
      }
      powerState[t] = 1;
      powerS[t] = sTest;
    }
    keys.resize(n);
    for (std::size_t k = 0; k < n; ++k)
    {
      // key(e) = 2 c . e + r^2 - |c|^2 with c = c0 + s n, r^2 = r0^2 + s^2: the s^2 cancel.
      const std::uint32_t t = list[k];
      const auto& circle = circles[static_cast<std::size_t>(this->Fragments[t].Source)];
      const Plane& p = planes[t];
      const double sk = powerS[t];
      const double c[3] = { circle[0] + sk * p[0], circle[1] + sk * p[1], circle[2] + sk * p[2] };
      keys[k] = Plane{ 2 * c[0],
        2 * c[1],
        2 * c[2],
        circle[3] - (circle[0] * circle[0] + circle[1] * circle[1] + circle[2] * circle[2]) -
          2 * sk * (p[0] * circle[0] + p[1] * circle[1] + p[2] * circle[2]) };
    }
    return true;
  };

  // The unit eigenvectors of the two largest eigenvalues of the covariance of the fragments'
  // vertices (Jacobi rotations); returns how many were found (0 for degenerate input).
  // With centres: of the fragments' bounding-sphere centres (one point per fragment).
  auto principalAxes =
    [&](const std::vector<std::uint32_t>& frags, bool centres, V3& first, V3& second)
  {
    // One pass, the points shifted by the first one against cancellation.
    double a[3][3] = { { 0, 0, 0 }, { 0, 0, 0 }, { 0, 0, 0 } };
    double sum[3] = { 0, 0, 0 };
    std::size_t nv = 0;
    if (frags.empty())
    {
      return std::size_t(0);
    }
    const V3 origin = this->Vertices[this->Fragments[frags[0]].First];
    auto add = [&](const double* v)
    {
      const double d[3] = { v[0] - origin[0], v[1] - origin[1], v[2] - origin[2] };
      for (int r = 0; r < 3; ++r)
      {
        sum[r] += d[r];
        for (int c = r; c < 3; ++c)
        {
          a[r][c] += d[r] * d[c];
        }
      }
      ++nv;
    };
    for (std::uint32_t f : frags)
    {
      if (centres)
      {
        add(spheres[f].data());
        continue;
      }
      const Fragment& fr = this->Fragments[f];
      for (std::uint32_t k = 0; k < fr.Count; ++k)
      {
        add(this->Vertices[fr.First + k].data());
      }
    }
    if (nv < 3)
    {
      return std::size_t(0);
    }
    for (int r = 0; r < 3; ++r)
    {
      for (int c = r; c < 3; ++c)
      {
        a[r][c] -= sum[r] * sum[c] / static_cast<double>(nv);
        a[c][r] = a[r][c];
      }
    }
    double e[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } }; // columns: eigenvectors
    for (int sweep = 0; sweep < 16; ++sweep)
    {
      const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
      const double diag = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
      if (!(off > 1e-24 * diag))
      {
        break;
      }
      for (int p = 0; p < 2; ++p)
      {
        for (int q = p + 1; q < 3; ++q)
        {
          if (a[p][q] == 0)
          {
            continue;
          }
          const double theta = (a[q][q] - a[p][p]) / (2 * a[p][q]);
          const double t =
            (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1));
          const double c = 1 / std::sqrt(t * t + 1);
          const double sn = t * c;
          for (int k = 0; k < 3; ++k)
          {
            const double akp = a[k][p];
            const double akq = a[k][q];
            a[k][p] = c * akp - sn * akq;
            a[k][q] = sn * akp + c * akq;
          }
          for (int k = 0; k < 3; ++k)
          {
            const double apk = a[p][k];
            const double aqk = a[q][k];
            a[p][k] = c * apk - sn * aqk;
            a[q][k] = sn * apk + c * aqk;
          }
          for (int k = 0; k < 3; ++k)
          {
            const double ekp = e[k][p];
            const double ekq = e[k][q];
            e[k][p] = c * ekp - sn * ekq;
            e[k][q] = sn * ekp + c * ekq;
          }
        }
      }
    }
    int order[3] = { 0, 1, 2 };
    std::sort(order, order + 3, [&](int x, int y) { return a[x][x] > a[y][y]; });
    if (!(a[order[1]][order[1]] > 0))
    {
      return std::size_t(0);
    }
    for (int k = 0; k < 3; ++k)
    {
      first[static_cast<std::size_t>(k)] = e[k][order[0]];
      second[static_cast<std::size_t>(k)] = e[k][order[1]];
    }
    return std::size_t(2);
  };

  std::vector<WorkItem> work;
  this->Nodes.emplace_back();
  work.push_back({ 0, 1, std::move(all), {} });
  std::vector<std::uint32_t> sample;
  std::vector<double> tmp;
  std::vector<double> los;
  std::vector<double> his;
  SortScratch sortScratch;
  // The best free plane d.x = offset along the unit direction d (axis: its index, or -1) for
  // the sampled fragments: over all offsets through an extreme vertex of one of them, the
  // least SplitWeight * spanning + |front - back| with fragments on both sides (exact, from
  // the sorted extents). Returns the score (max() when no such plane exists).
  auto sweepPlane = [&](const V3& d, int axis, double& offset)
  {
    los.clear();
    his.clear();
    for (std::uint32_t f : sample)
    {
      if (axis >= 0)
      {
        los.push_back(boxes[f][static_cast<std::size_t>(2 * axis)]);
        his.push_back(boxes[f][static_cast<std::size_t>(2 * axis + 1)]);
        continue;
      }
      const Fragment& fr = this->Fragments[f];
      double a = std::numeric_limits<double>::max();
      double b = -a;
      for (std::uint32_t k = 0; k < fr.Count; ++k)
      {
        const V3& v = this->Vertices[fr.First + k];
        const double x = d[0] * v[0] + d[1] * v[1] + d[2] * v[2];
        a = std::min(a, x);
        b = std::max(b, x);
      }
      los.push_back(a);
      his.push_back(b);
    }
    // The his first, carrying the los along: the los are then nearly sorted (small polygons:
    // lo close to hi), which the insertion sort of the second call finishes in few moves.
    sortValues<true>(his, &los, sortScratch);
    sortValues<false>(los, nullptr, sortScratch);
    const std::size_t n = los.size();
    const double weight = options.SplitWeight;
    double best = std::numeric_limits<double>::max();
    // At offset x the fragments with lo >= x - tol are in front (i: those below), those with
    // hi <= x + tol behind (j), the others spanning (as classify() would count them). The
    // offsets: every hi (the plane touches a fragment from above); an offset at a lo or
    // between the extremes has the counts of the next extreme below it, or worse ones.
    auto consider = [&](double x, std::size_t i, std::size_t j)
    {
      const std::size_t front = n - i;
      const std::size_t back = j;
      const double spanning = i > j ? static_cast<double>(i - j) : 0.0;
      const double s =
        weight * spanning + std::abs(static_cast<double>(front) - static_cast<double>(back));
      if (front > 0 && back > 0 && front + back < 2 * n && s < best)
      {
        best = s;
        offset = x;
      }
    };
    std::size_t i = 0;
    std::size_t j = 0;
    for (std::size_t b = 0; b < n; ++b)
    {
      const double x = his[b];
      while (i < n && los[i] < x - tol)
      {
        ++i;
      }
      j = std::max(j, b + 1);
      while (j < n && his[j] <= x + tol)
      {
        ++j;
      }
      consider(x, i, j);
    }
    return best;
  };
  std::vector<V3> frontPoly;
  std::vector<V3> backPoly;
  constexpr std::uint32_t NoWitness = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::array<std::uint32_t, 3>> separatorWitness;
  const std::size_t witnessCount = static_cast<std::size_t>(options.SeparatorSplits) + 1;
  std::vector<std::uint32_t> listStamp;
  std::uint32_t visit = 0;
  std::vector<std::uint8_t> knownPeel;
  std::vector<std::size_t> deferred;
  while (!work.empty())
  {
    WorkItem item = std::move(work.back());
    work.pop_back();
    this->Depth = std::max(this->Depth, item.Level);
    std::vector<std::uint32_t>& list = item.Fragments;
    const std::size_t m = list.size();
    // In a chain of peels the plane is known: an ancestor proved that it splits nothing.
    const bool peeling = !item.Peels.empty();
    std::vector<std::uint32_t> peels;
    peels.swap(item.Peels);
    // The fragments the score is evaluated on.
    sample.clear();
    const auto sampleSize = static_cast<std::size_t>(std::max<double>(
      options.ScoreSample, options.SampleGrowth * std::sqrt(static_cast<double>(m))));
    if (peeling)
    {
      // No search: no sample.
    }
    else if (m <= sampleSize)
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
    std::size_t span = 0;
    bool complete = false; // the last score() counted every sampled fragment
    // With a bound: stops (returning the bound) as soon as the score cannot be below it.
    auto score = [&](const Plane& p,
                   std::size_t& front,
                   std::size_t& back,
                   double bound = std::numeric_limits<double>::max())
    {
      span = 0;
      front = back = 0;
      complete = false;
      const std::size_t n = sample.size();
      for (std::size_t k = 0; k < n; ++k)
      {
        const int side = classify(p, sample[k]);
        span += side == Spanning;
        front += side == FrontSide;
        back += side == BackSide;
        if ((k & 7) == 7 && k + 1 < n)
        {
          const double imbalance =
            std::abs(static_cast<double>(front) - static_cast<double>(back)) -
            static_cast<double>(n - 1 - k);
          if (options.SplitWeight * static_cast<double>(span) + std::max(0.0, imbalance) >= bound)
          {
            return bound;
          }
        }
      }
      complete = true;
      return options.SplitWeight * static_cast<double>(span) +
             std::abs(static_cast<double>(front) - static_cast<double>(back));
    };

    Plane bestPlane = planes[peeling ? peels.back() : list[0]];
    if (peeling)
    {
      peels.pop_back();
    }
    double bestScore = std::numeric_limits<double>::max();
    bool bestFree = false;
    // The splits of the best plane of the separator scan (none: more than SeparatorSplits).
    std::size_t bestSeparatorSpans = std::numeric_limits<std::size_t>::max();
    const bool sweeping = options.SweepPlanes && options.FreePlanes && m > 2 && !peeling;

    // Polygon-plane candidates.
    double candidates = options.Candidates;
    if (options.CandidateGrowth > 0 && m > static_cast<std::size_t>(options.ScoreSample))
    {
      candidates += options.CandidateGrowth *
                    std::log2(static_cast<double>(m) / std::max(1, options.ScoreSample));
    }
    const std::size_t tries = peeling ? 0
                              : m <= static_cast<std::size_t>(std::max(0, options.ExhaustiveBelow))
                                ? m
                                : std::min<std::size_t>(m, static_cast<std::size_t>(candidates));
    std::uniform_int_distribution<std::size_t> pickCandidate(0, m - 1);
    const bool separated =
      !peeling && m > 2 && m <= static_cast<std::size_t>(options.SeparatorBelow);
    bool scanned = false;
    // A candidate with sampled fragments on both sides (or split) proves the node is not a
    // convex cluster; only nodes without such a witness get the exact O(m^2) test.
    bool mayBeCluster = m >= 2 && m <= static_cast<std::size_t>(options.ClusterBelow) && !peeling;
    std::size_t c = 0;
    // Until a witness is found each candidate is counted in full; then only as far as it can
    // still beat the best.
    auto tryCandidate = [&]()
    {
      const std::uint32_t f = tries == m ? list[c] : list[pickCandidate(rng)];
      if (scanned)
      {
        // Scored exactly by the separator scan unless it split witnessCount fragments.
        std::size_t known = 0;
        for (std::uint32_t w : separatorWitness[f])
        {
          known += w != NoWitness && listStamp[w] == visit;
        }
        if (known < witnessCount)
        {
          return;
        }
      }
      std::size_t front = 0;
      std::size_t back = 0;
      const double s = score(
        planes[f], front, back, mayBeCluster ? std::numeric_limits<double>::max() : bestScore);
      if (s < bestScore)
      {
        bestScore = s;
        bestPlane = planes[f];
        bestFree = false;
      }
      // Counted on the whole list without a split and nothing on one side: a peel.
      if (options.PeelChains && complete && sample.size() == m && span == 0 &&
          (front == 0 || back == 0))
      {
        peels.push_back(f);
      }
      if ((front > 0 && back > 0) || span > 0)
      {
        mayBeCluster = false;
      }
    };
    for (; c < tries && mayBeCluster; ++c)
    {
      tryCandidate();
    }
    // A leaf of the whole list: a convex cluster or a power leaf (inner: their planes or keys).
    const bool cluster = mayBeCluster && convexCluster(list, inner);
    if (cluster || (!peeling && m >= 2 && m <= static_cast<std::size_t>(options.PowerBelow) &&
                     powerCluster(list, item.Node, inner)))
    {
      Node& node = this->Nodes[static_cast<std::size_t>(item.Node)];
      node.Cluster = cluster;
      node.Sorted = !cluster;
      node.First = static_cast<std::uint32_t>(this->NodeFragments.size());
      node.Count = static_cast<std::uint32_t>(m);
      this->NodeFragments.insert(this->NodeFragments.end(), list.begin(), list.end());
      this->ClusterPlanes.insert(this->ClusterPlanes.end(), inner.begin(), inner.end());
      ++(cluster ? this->Clusters : this->PowerLeaves);
      (cluster ? this->ClusterFragments : this->PowerFragments) += m;
      continue;
    }
    if (separated)
    {
      // Separators: the plane of every polygon is scored exactly if it splits at most
      // SeparatorSplits fragments; the count stops at the next split fragment (on a curved
      // patch a polygon's plane crosses about sqrt(m) of the m fragments, most of them near
      // the polygon: the count starts with the polygon's neighbours in the list) or as soon as
      // the score cannot win. Random candidates miss most of these planes, which on a
      // connected surface are the cheap cuts of the nodes of 16-128 fragments.
      // The split fragments found are the plane's witnesses: a witness that reached a
      // descendant whole is split there as well, so a plane with SeparatorSplits + 1 witnesses
      // in the list (stamped with the node's visit) is not counted again.
      scanned = true;
      ++visit;
      separatorWitness.resize(this->Fragments.size(), { NoWitness, NoWitness, NoWitness });
      listStamp.resize(this->Fragments.size(), 0);
      knownPeel.resize(this->Fragments.size(), 0);
      loadSpheres(list);
      for (std::uint32_t g : list)
      {
        listStamp[g] = visit;
      }
      auto scanPlane = [&](std::size_t i)
      {
        const std::uint32_t f = list[i];
        auto& witness = separatorWitness[f];
        // The witnesses that reached this node whole are split here as well: they count from
        // the start (and are not counted again), so the scan only looks for the others.
        std::array<std::uint32_t, 3> known{ { NoWitness, NoWitness, NoWitness } };
        std::size_t spans = 0;
        for (std::size_t k = 0; k < witnessCount; ++k)
        {
          if (witness[k] != NoWitness && listStamp[witness[k]] == visit)
          {
            known[spans++] = witness[k];
          }
        }
        if (spans == witnessCount || options.SplitWeight * static_cast<double>(spans) >= bestScore)
        {
          return;
        }
        witness = known;
        const Plane& p = planes[f];
        std::size_t front = 0;
        std::size_t back = 0;
        std::size_t at = i;
        for (std::size_t k = 0; k < m; ++k)
        {
          at = at + 1 == m ? 0 : at + 1;
          const std::uint32_t g = list[at];
          // The bounding spheres first (as classify() does), from the arrays of the list.
          const double d = p[0] * clusterX[at] + p[1] * clusterY[at] + p[2] * clusterZ[at] + p[3];
          const int side = d > clusterR[at]    ? static_cast<int>(FrontSide)
                           : d < -clusterR[at] ? static_cast<int>(BackSide)
                           : g == f            ? static_cast<int>(OnPlane)
                                               : classify(p, g);
          if (side == Spanning && g != known[0] && g != known[1])
          {
            witness[spans++] = g;
            if (spans == witnessCount)
            {
              return;
            }
          }
          front += side == FrontSide;
          back += side == BackSide;
          if ((k & 7) == 7)
          {
            const double imbalance =
              std::abs(static_cast<double>(front) - static_cast<double>(back)) -
              static_cast<double>(m - 1 - k);
            if (options.SplitWeight * static_cast<double>(spans) + std::max(0.0, imbalance) >=
                bestScore)
            {
              return;
            }
          }
        }
        const double s = options.SplitWeight * static_cast<double>(spans) +
                         std::abs(static_cast<double>(front) - static_cast<double>(back));
        if (s < bestScore)
        {
          bestScore = s;
          bestPlane = p;
          bestFree = false;
          bestSeparatorSpans = spans;
        }
        if (spans == 0 && (front == 0 || back == 0))
        {
          knownPeel[f] = 1;
        }
      };
      // Known peels (all others on one side, in an ancestor and so here: they score about
      // m - 1) last, and only while they can still win.
      deferred.clear();
      for (std::size_t i = 0; i < m; ++i)
      {
        if (knownPeel[list[i]])
        {
          deferred.push_back(i);
          continue;
        }
        scanPlane(i);
      }
      for (std::size_t i : deferred)
      {
        if (static_cast<double>(m - 1) < bestScore)
        {
          scanPlane(i);
        }
      }
    }
    // After the separators, a polygon plane that splits a fragment scores at least SplitWeight.
    const bool settled =
      separated && bestScore <= options.SplitWeight * static_cast<double>(witnessCount);
    // In nodes of at most SeparatorSettleBelow fragments a separator that splits nothing ends
    // the search whatever its imbalance: the swept planes are not tried.
    const bool sweepSettled =
      separated &&
      (bestScore <= options.SplitWeight ||
        (bestSeparatorSpans == 0 && m <= static_cast<std::size_t>(options.SeparatorSettleBelow)));
    if (settled)
    {
      c = tries;
    }
    if (sweeping && !sweepSettled)
    {
      // Free planes before the remaining polygon planes (their scores bound those): along x,
      // y, z and, with PrincipalPlanes, the two main axes of the sampled fragments' centres,
      // each at its best offset through an extreme vertex of a sampled fragment. A plane of
      // score 0 or 1 (no split, balanced) cannot be beaten by more than 1: the search stops.
      std::array<V3, 5> directions{ { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } } };
      std::size_t count = 3;
      std::array<Plane, 5> swept;
      std::size_t found = 0;
      double sweptScore = std::numeric_limits<double>::max();
      Plane sweptPlane{ 0, 0, 1, 0 };
      for (std::size_t a = 0; a < count && std::min(sweptScore, bestScore) > 1; ++a)
      {
        const V3& d = directions[a];
        double offset = 0;
        const double s = sweepPlane(d, a < 3 ? static_cast<int>(a) : -1, offset);
        if (s < std::numeric_limits<double>::max())
        {
          swept[found++] = Plane{ d[0], d[1], d[2], -offset };
        }
        if (s < sweptScore)
        {
          sweptScore = s;
          sweptPlane = Plane{ d[0], d[1], d[2], -offset };
        }
        if (a == 2 && options.PrincipalPlanes && std::min(sweptScore, bestScore) > 1)
        {
          count += principalAxes(sample, true, directions[3], directions[4]);
        }
      }
      if (m > sample.size() && found > 0)
      {
        // The offsets are optimal for the sample they were swept on, so their scores there
        // are biased low (a plane that splits 1 % of a large node's polygons has an offset
        // splitting none of 200 of them): score the planes on a fresh sample, which the
        // remaining polygon planes are then scored on as well.
        std::uniform_int_distribution<std::size_t> pick(0, m - 1);
        for (std::uint32_t& f : sample)
        {
          f = list[pick(rng)];
        }
        sweptScore = std::numeric_limits<double>::max();
        for (std::size_t k = 0; k < found; ++k)
        {
          std::size_t front = 0;
          std::size_t back = 0;
          const double s = score(swept[k], front, back, sweptScore);
          if (s < sweptScore)
          {
            sweptScore = s;
            sweptPlane = swept[k];
          }
        }
      }
      if (separated && sweptScore >= options.SplitWeight)
      {
        // A free plane that splits: the scan scored every polygon plane of few splits
        // exactly, and on connected surfaces such cuts leave worse children than their score.
        sweptScore += options.SeparatorFreeBias;
      }
      if (sweptScore < bestScore)
      {
        bestScore = sweptScore;
        bestPlane = sweptPlane;
        bestFree = true;
      }
    }
    for (; c < tries; ++c)
    {
      tryCandidate();
    }
    if (!sweeping && options.FreePlanes && m > 2 && !peeling)
    {
      // Free planes at the 35 %, 50 % and 65 % quantiles of the sampled vertices' coordinates
      // along the axes (planes through vertices cut fewer polygons of structured meshes) and,
      // with PrincipalPlanes, along the two main axes of the sampled vertices' covariance: a cut
      // across a surface patch's length crosses the fewest polygons.
      if (options.FreePlanes && m > 2)
      {
        std::array<V3, 5> directions{ { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } } };
        std::size_t count = 3;
        if (options.PrincipalPlanes)
        {
          count += principalAxes(sample, false, directions[3], directions[4]);
        }
        for (std::size_t a = 0; a < count; ++a)
        {
          const V3& d = directions[a];
          tmp.clear();
          for (std::uint32_t f : sample)
          {
            const Fragment& fr = this->Fragments[f];
            for (std::uint32_t k = 0; k < fr.Count; ++k)
            {
              const V3& v = this->Vertices[fr.First + k];
              tmp.push_back(d[0] * v[0] + d[1] * v[1] + d[2] * v[2]);
            }
          }
          // The median first; the other two quantiles then lie in its lower and upper part.
          const auto half = static_cast<std::ptrdiff_t>(0.5 * static_cast<double>(tmp.size() - 1));
          for (double quantile : { 0.5, 0.35, 0.65 })
          {
            const auto at =
              static_cast<std::ptrdiff_t>(quantile * static_cast<double>(tmp.size() - 1));
            if (quantile == 0.5)
            {
              std::nth_element(tmp.begin(), tmp.begin() + at, tmp.end());
            }
            else if (at < half)
            {
              std::nth_element(tmp.begin(), tmp.begin() + at, tmp.begin() + half);
            }
            else if (at > half)
            {
              std::nth_element(tmp.begin() + half + 1, tmp.begin() + at, tmp.end());
            }
            const Plane p{ d[0], d[1], d[2], -tmp[static_cast<std::size_t>(at)] };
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
            const std::uint8_t state = powerState[f];
            const double sf = powerS[f];
            const std::array<std::uint32_t, 2> binding = powerBinding[f];
            powerState.push_back(state);
            powerS.push_back(sf);
            powerBinding.push_back(binding);
            fragmentNode.push_back(-1);
            addSphere(piece.First, piece.Count);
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
    this->ClusterPlanes.resize(this->NodeFragments.size(), Plane{ 0, 0, 0, 0 });
    std::vector<std::uint32_t>().swap(list);
    // Peel chains: a node that split nothing and has one child only passes its list less the
    // fragments in its plane on, so the peels of its list are peels of the child. After a
    // search that ended so, every fragment of the child is tested (a test stops at the first
    // fragment on each side; O(m^2) at most, against a search per link of the chain); in a
    // chain the remaining peels are handed on.
    std::vector<std::uint32_t> childPeels;
    const std::vector<std::uint32_t>& child = frontList.empty() ? backList : frontList;
    const bool chain = options.PeelChains && on.size() + frontList.size() + backList.size() == m &&
                       (frontList.empty() || backList.empty()) && child.size() > 2;
    if (chain && !peeling && child.size() <= PeelTestBelow)
    {
      knownPeel.resize(this->Fragments.size(), 0);
      for (std::uint32_t f : child)
      {
        if (separated)
        {
          // The child is the list less the fragments in the plane: a witness stamped for the
          // list is in the child (or in the plane: then a peel is missed, which costs a search).
          bool known = false;
          for (std::uint32_t w : separatorWitness[f])
          {
            known |= w != NoWitness && listStamp[w] == visit;
          }
          if (known)
          {
            continue;
          }
        }
        const Plane& p = planes[f];
        int sides = OnPlane;
        for (std::uint32_t g : child)
        {
          sides |= g == f ? static_cast<int>(OnPlane) : classify(p, g);
          if (sides == Spanning)
          {
            break;
          }
        }
        if (sides != Spanning)
        {
          childPeels.push_back(f);
          knownPeel[f] = 1;
        }
      }
      if (childPeels.size() == child.size() &&
          child.size() <= static_cast<std::size_t>(options.ClusterBelow))
      {
        childPeels.clear(); // a convex cluster, which the child's own search finds
      }
    }
    else if (chain && !peels.empty())
    {
      std::sort(peels.begin(), peels.end());
      peels.erase(std::unique(peels.begin(), peels.end()), peels.end());
      for (std::uint32_t f : peels)
      {
        if (std::find(on.begin(), on.end(), f) == on.end())
        {
          childPeels.push_back(f);
        }
      }
    }
    if (!frontList.empty())
    {
      const auto id = static_cast<std::int32_t>(this->Nodes.size());
      this->Nodes[static_cast<std::size_t>(item.Node)].Front = id;
      this->Nodes.emplace_back();
      for (std::uint32_t f : frontList)
      {
        fragmentNode[f] = id;
      }
      work.push_back({ id, item.Level + 1, std::move(frontList), std::move(childPeels) });
    }
    if (!backList.empty())
    {
      const auto id = static_cast<std::int32_t>(this->Nodes.size());
      this->Nodes[static_cast<std::size_t>(item.Node)].Back = id;
      this->Nodes.emplace_back();
      for (std::uint32_t f : backList)
      {
        fragmentNode[f] = id;
      }
      work.push_back({ id, item.Level + 1, std::move(backList), std::move(childPeels) });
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
  // Every fragment comes out exactly once: write into place.
  order.resize(this->NodeFragments.size());
  std::uint32_t* out = order.data();
  const V3 e{ eye[0], eye[1], eye[2] };
  // In-order walk, far side first: one stack entry per split node (the node and its near
  // side), pushed when the walk goes down its far side and popped when that is done.
  std::vector<std::pair<std::int32_t, std::int32_t>> stack;
  std::vector<std::pair<double, std::uint32_t>> keyed;
  std::int32_t id = 0;
  while (true)
  {
    while (id >= 0)
    {
      const Node& n = this->Nodes[static_cast<std::size_t>(id)];
      if (n.Sorted)
      {
        // Ascending key = descending power distance: a fragment that hides another from the
        // eye has the larger key (see Options::PowerBelow), so it comes after it.
        keyed.clear();
        for (std::uint32_t k = n.First; k < n.First + n.Count; ++k)
        {
          keyed.emplace_back(eval(this->ClusterPlanes[k], e), this->NodeFragments[k]);
        }
        std::sort(keyed.begin(), keyed.end());
        for (const auto& entry : keyed)
        {
          *out++ = entry.second;
        }
        id = -1;
        break;
      }
      if (n.Cluster)
      {
        // The fragments with the eye on the others' side first (from the front of the
        // cluster's slot), those facing the eye from outside after them (from its back).
        std::uint32_t* inner = out;
        std::uint32_t* outer = out + n.Count;
        for (std::uint32_t k = n.First; k < n.First + n.Count; ++k)
        {
          if (eval(this->ClusterPlanes[k], e) >= 0)
          {
            *inner++ = this->NodeFragments[k];
          }
          else
          {
            *--outer = this->NodeFragments[k];
          }
        }
        out += n.Count;
        id = -1;
        break;
      }
      const bool eyeInFront = eval(n.Plane, e) >= 0;
      stack.emplace_back(id, eyeInFront ? n.Front : n.Back);
      id = eyeInFront ? n.Back : n.Front;
    }
    if (stack.empty())
    {
      break;
    }
    const auto [node, nearSide] = stack.back();
    stack.pop_back();
    const Node& n = this->Nodes[static_cast<std::size_t>(node)];
    out = std::copy(
      this->NodeFragments.begin() + n.First, this->NodeFragments.begin() + n.First + n.Count, out);
    id = nearSide;
  }
}
} // namespace parallax
