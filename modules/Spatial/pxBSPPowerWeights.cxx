// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxBSPPowerWeights.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace parallax
{
namespace
{
using V3 = std::array<double, 3>;

/** Power weights: the margin sought for the triangles without a ball (units of L^2, below). */
constexpr double WeightMargin = 0.1;
/** Power weights: the pull of the weights towards 0 (relative to the bound). */
constexpr double WeightPull = 1e-3;

/**
 * Power weights (see Options::PowerWeightSweeps): one constraint of triangle t, the point
 * Point of its neighbourhood (normalised by t's mean squared edge L^2: the unweighted power
 * Q of the point with respect to t's circumsphere over L^2, its height H over t's plane over
 * L, the barycentric coordinates L0, L1, L2 of its projection on the plane). With weights w
 * and the ball's centre at sigma L along t's normal the constraint is
 * Q + (L0 w_0 + L1 w_1 + L2 w_2 - w_Point) / L^2 - 2 sigma H >= 0 (w_i: t's corners).
 */
struct WeightEntry
{
  std::uint32_t Point;
  float L0;
  float L1;
  float L2;
  float Q;
  float H;
};

} // namespace

bool bspWeightedCircle(const std::array<double, 3> (&v)[3],
  const double (&w)[3],
  std::array<double, 3>& centre,
  double& radius2)
{
  // e_i . (c - v0) = (|e_i|^2 - w_i + w_0) / 2 in the plane: c = v0 + (m2 (n x e1) + m1 (e2 x
  // n)) / (2 |n|^2), n = e1 x e2 (not normalised), m_i = |e_i|^2 - w_i + w_0.
  const V3 e1{ v[1][0] - v[0][0], v[1][1] - v[0][1], v[1][2] - v[0][2] };
  const V3 e2{ v[2][0] - v[0][0], v[2][1] - v[0][1], v[2][2] - v[0][2] };
  const V3 n{
    e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]
  };
  const double len2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
  if (!(len2 > 0))
  {
    return false;
  }
  const V3 u{
    n[1] * e1[2] - n[2] * e1[1], n[2] * e1[0] - n[0] * e1[2], n[0] * e1[1] - n[1] * e1[0]
  };
  const V3 x{
    e2[1] * n[2] - e2[2] * n[1], e2[2] * n[0] - e2[0] * n[2], e2[0] * n[1] - e2[1] * n[0]
  };
  const double m1 = e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2] - w[1] + w[0];
  const double m2 = e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2] - w[2] + w[0];
  for (std::size_t a = 0; a < 3; ++a)
  {
    centre[a] = v[0][a] + (m2 * u[a] + m1 * x[a]) / (2 * len2);
  }
  radius2 = -std::numeric_limits<double>::max();
  for (std::size_t k = 0; k < 3; ++k)
  {
    const double dx = v[k][0] - centre[0];
    const double dy = v[k][1] - centre[1];
    const double dz = v[k][2] - centre[2];
    radius2 = std::max(radius2, dx * dx + dy * dy + dz * dz - w[k]);
  }
  return true;
}

void bspPowerWeights(const TriangleMesh& mesh,
  const BSPTree::Options& options,
  double tol,
  std::vector<double>& weights,
  std::size_t& before,
  std::size_t& after)
{
  const std::size_t np = mesh.numberOfPoints();
  const std::size_t nt = mesh.numberOfTriangles();
  weights.assign(np, 0.0);
  before = after = 0;
  auto point = [&](std::size_t id) {
    return V3{ mesh.Points[3 * id], mesh.Points[3 * id + 1], mesh.Points[3 * id + 2] };
  };
  auto valid = [&](std::size_t t)
  {
    for (std::size_t k = 0; k < 3; ++k)
    {
      const auto id = mesh.Triangles[3 * t + k];
      if (id < 0 || static_cast<std::size_t>(id) >= np)
      {
        return false;
      }
    }
    return true;
  };
  // Points -> triangles (CSR) and each point's bound.
  std::vector<std::uint32_t> start(np + 1, 0);
  std::vector<double> bound(np, std::numeric_limits<double>::max());
  for (std::size_t t = 0; t < nt; ++t)
  {
    if (!valid(t))
    {
      continue;
    }
    for (std::size_t k = 0; k < 3; ++k)
    {
      const auto a = static_cast<std::size_t>(mesh.Triangles[3 * t + k]);
      const auto b = static_cast<std::size_t>(mesh.Triangles[3 * t + (k + 1) % 3]);
      ++start[a + 1];
      const V3 pa = point(a);
      const V3 pb = point(b);
      const double l = (pa[0] - pb[0]) * (pa[0] - pb[0]) + (pa[1] - pb[1]) * (pa[1] - pb[1]) +
                       (pa[2] - pb[2]) * (pa[2] - pb[2]);
      bound[a] = std::min(bound[a], l);
      bound[b] = std::min(bound[b], l);
    }
  }
  for (std::size_t i = 0; i < np; ++i)
  {
    start[i + 1] += start[i];
    bound[i] =
      bound[i] < std::numeric_limits<double>::max() ? options.PowerWeightBound * bound[i] : 0.0;
  }
  std::vector<std::uint32_t> star(start[np]);
  {
    std::vector<std::uint32_t> at(start.begin(), start.end() - 1);
    for (std::size_t t = 0; t < nt; ++t)
    {
      if (!valid(t))
      {
        continue;
      }
      for (std::size_t k = 0; k < 3; ++k)
      {
        star[at[static_cast<std::size_t>(mesh.Triangles[3 * t + k])]++] =
          static_cast<std::uint32_t>(t);
      }
    }
  }
  // The constraints.
  std::vector<std::uint32_t> first(nt + 1, 0);
  std::vector<WeightEntry> entries;
  entries.reserve((options.PowerWeightRing == 0 ? 3 : 12) * nt);
  std::vector<double> scale2(nt, 0.0); // L^2
  std::vector<double> reach(nt, 0.0);  // the reach and the tolerance, in units of L and L^2
  std::vector<double> slackTol(nt, 0.0);
  std::vector<std::uint32_t> stamp(np, std::numeric_limits<std::uint32_t>::max());
  std::vector<std::uint32_t> gathered;
  // Each point's neighbours (the other corners of its triangles, once each).
  std::vector<std::uint32_t> ringStart(np + 1, 0);
  std::vector<std::uint32_t> ring;
  ring.reserve(options.PowerWeightRing == 0 ? 0 : start[np]);
  for (std::size_t i = 0; i < np && options.PowerWeightRing > 0; ++i)
  {
    stamp[i] = static_cast<std::uint32_t>(i);
    for (std::uint32_t s = start[i]; s < start[i + 1]; ++s)
    {
      for (std::size_t k = 0; k < 3; ++k)
      {
        const auto q = static_cast<std::size_t>(mesh.Triangles[3 * star[s] + k]);
        if (stamp[q] != i)
        {
          stamp[q] = static_cast<std::uint32_t>(i);
          ring.push_back(static_cast<std::uint32_t>(q));
        }
      }
    }
    ringStart[i + 1] = static_cast<std::uint32_t>(ring.size());
  }
  std::fill(stamp.begin(), stamp.end(), std::numeric_limits<std::uint32_t>::max());
  for (std::size_t t = 0; t < nt; ++t)
  {
    first[t] = static_cast<std::uint32_t>(entries.size());
    if (!valid(t))
    {
      continue;
    }
    std::size_t ids[3];
    V3 v[3];
    for (std::size_t k = 0; k < 3; ++k)
    {
      ids[k] = static_cast<std::size_t>(mesh.Triangles[3 * t + k]);
      v[k] = point(ids[k]);
    }
    const V3 e1{ v[1][0] - v[0][0], v[1][1] - v[0][1], v[1][2] - v[0][2] };
    const V3 e2{ v[2][0] - v[0][0], v[2][1] - v[0][1], v[2][2] - v[0][2] };
    const V3 n{
      e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]
    };
    const double len2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    const double len = std::sqrt(len2);
    if (!(len > 0))
    {
      continue;
    }
    const double g11 = e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2];
    const double g12 = e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2];
    const double g22 = e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2];
    const double det = g11 * g22 - g12 * g12;
    if (!(det > 0))
    {
      continue;
    }
    V3 c;
    double r2 = 0;
    const double none[3] = { 0, 0, 0 };
    bspWeightedCircle(v, none, c, r2);
    const double g33 = g11 + g22 - 2 * g12;
    const double l2 = (g11 + g22 + g33) / 3;
    const double l = std::sqrt(l2);
    scale2[t] = l2;
    reach[t] = options.PowerReach * std::sqrt(r2) / l;
    slackTol[t] = 2 * tol * std::sqrt(r2) / l2;
    gathered.clear();
    for (std::size_t k = 0; k < 3; ++k)
    {
      stamp[ids[k]] = static_cast<std::uint32_t>(t);
    }
    auto gather = [&](std::size_t around)
    {
      for (std::uint32_t s = ringStart[around]; s < ringStart[around + 1]; ++s)
      {
        const std::uint32_t q = ring[s];
        if (stamp[q] != t)
        {
          stamp[q] = static_cast<std::uint32_t>(t);
          gathered.push_back(q);
        }
      }
    };
    if (options.PowerWeightRing == 0)
    {
      // The corners opposite t's edges only.
      for (std::size_t k = 0; k < 3; ++k)
      {
        const std::size_t a = ids[k];
        const std::size_t b = ids[(k + 1) % 3];
        for (std::uint32_t s = start[a]; s < start[a + 1]; ++s)
        {
          const std::size_t across = star[s];
          if (across == t)
          {
            continue;
          }
          std::size_t third = np;
          bool hasB = false;
          for (std::size_t j = 0; j < 3; ++j)
          {
            const auto q = static_cast<std::size_t>(mesh.Triangles[3 * across + j]);
            hasB |= q == b;
            third = q != a && q != b ? q : third;
          }
          if (hasB && third < np && stamp[third] != t)
          {
            stamp[third] = static_cast<std::uint32_t>(t);
            gathered.push_back(static_cast<std::uint32_t>(third));
          }
        }
      }
    }
    else
    {
      for (std::size_t k = 0; k < 3; ++k)
      {
        gather(ids[k]);
      }
    }
    if (options.PowerWeightRing >= 2)
    {
      const std::size_t ring1 = gathered.size();
      for (std::size_t k = 0; k < ring1; ++k)
      {
        gather(gathered[k]);
      }
    }
    const double invDet = 1 / det;
    const double invLen = 1 / len;
    const double invL = 1 / l;
    const double invL2 = 1 / l2;
    for (const std::uint32_t q : gathered)
    {
      const V3 p = point(q);
      const V3 d{ p[0] - v[0][0], p[1] - v[0][1], p[2] - v[0][2] };
      const double d1 = e1[0] * d[0] + e1[1] * d[1] + e1[2] * d[2];
      const double d2 = e2[0] * d[0] + e2[1] * d[1] + e2[2] * d[2];
      const double b1 = (g22 * d1 - g12 * d2) * invDet;
      const double b2 = (g11 * d2 - g12 * d1) * invDet;
      const double h = (n[0] * d[0] + n[1] * d[1] + n[2] * d[2]) * invLen;
      const double q0 = (p[0] - c[0]) * (p[0] - c[0]) + (p[1] - c[1]) * (p[1] - c[1]) +
                        (p[2] - c[2]) * (p[2] - c[2]) - r2;
      const double height = h * invL;
      entries.push_back({ q,
        static_cast<float>(1 - b1 - b2),
        static_cast<float>(b1),
        static_cast<float>(b2),
        static_cast<float>(q0 * invL2),
        static_cast<float>(height) });
    }
  }
  first[nt] = static_cast<std::uint32_t>(entries.size());

  // Passes over the triangles: each evaluates every triangle's constraints with the current
  // weights (the first pass gives before, the last after) and, but for the last, accumulates
  // the gradient and the diagonal of the Hessian of the squared violations (of the margin
  // target[t]) of the triangles that have no sigma, for one diagonal Newton step of the
  // weights (a pull towards 0 keeps them small where nothing binds). Triangles that are
  // feasible at the start but not with the margin (every triangle of a sphere, which has
  // none) seek no margin: pushing for one would break their neighbours.
  const int sweeps = options.PowerWeightSweeps;
  std::vector<float> target(nt, static_cast<float>(WeightMargin));
  std::vector<double> grad(np, 0.0);
  std::vector<double> hess(np, 0.0);
  std::vector<double> sigma(nt, 0.0);
  std::vector<double> slack;
  // Triangles whose constraints held with the margin in the last pass, and the points whose
  // weight the last step changed: such a triangle without a changed point holds still.
  std::vector<std::uint8_t> held(nt, 0);
  std::vector<std::uint8_t> moved(np, 1);
  for (int pass = 0; pass <= sweeps; ++pass)
  {
    const bool update = pass < sweeps;
    if (update)
    {
      std::fill(grad.begin(), grad.end(), 0.0);
      std::fill(hess.begin(), hess.end(), 0.0);
    }
    std::size_t feasible = 0;
    for (std::size_t t = 0; t < nt; ++t)
    {
      if (!(scale2[t] > 0))
      {
        continue;
      }
      const double inv = 1 / scale2[t];
      const auto c0 = static_cast<std::size_t>(mesh.Triangles[3 * t]);
      const auto c1 = static_cast<std::size_t>(mesh.Triangles[3 * t + 1]);
      const auto c2 = static_cast<std::size_t>(mesh.Triangles[3 * t + 2]);
      const double w0 = weights[c0];
      const double w1 = weights[c1];
      const double w2 = weights[c2];
      const std::uint32_t begin = first[t];
      const std::uint32_t end = first[t + 1];
      if (held[t])
      {
        bool still = !moved[c0] && !moved[c1] && !moved[c2];
        for (std::uint32_t e = begin; e < end && still; ++e)
        {
          still = !moved[entries[e].Point];
        }
        if (still)
        {
          ++feasible;
          continue;
        }
      }
      slack.resize(end - begin);
      // First the last sigma (most triangles keep theirs).
      const double sg0 = 2 * sigma[t];
      const double margin = target[t];
      bool ok = true;
      for (std::uint32_t e = begin; e < end; ++e)
      {
        const WeightEntry& c = entries[e];
        const double s = c.Q + (c.L0 * w0 + c.L1 * w1 + c.L2 * w2 - weights[c.Point]) * inv;
        slack[e - begin] = s;
        ok &= s - sg0 * c.H >= margin;
      }
      held[t] = ok;
      if (ok)
      {
        ++feasible;
        continue;
      }
      // The intervals of sigma with the margin and with the tolerance.
      double lo = -reach[t];
      double hi = reach[t];
      double loTol = lo;
      double hiTol = hi;
      bool flat = true;
      bool flatTol = true;
      const double admitted = slackTol[t];
      for (std::uint32_t e = begin; e < end; ++e)
      {
        const double s = slack[e - begin];
        const double h = entries[e].H;
        if (h == 0)
        {
          flat = flat && s >= margin;
          flatTol = flatTol && s >= -admitted;
          continue;
        }
        const double inv2h = 0.5 / h;
        if (h > 0)
        {
          hi = std::min(hi, (s - margin) * inv2h);
          hiTol = std::min(hiTol, (s + admitted) * inv2h);
        }
        else
        {
          lo = std::max(lo, (s - margin) * inv2h);
          loTol = std::max(loTol, (s + admitted) * inv2h);
        }
      }
      const bool feasibleTol = flatTol && loTol <= hiTol;
      feasible += feasibleTol;
      if (flat && lo <= hi)
      {
        sigma[t] = 0.5 * (lo + hi);
        held[t] = 1;
        continue;
      }
      if (feasibleTol && pass == 0)
      {
        target[t] = 0;
      }
      if (feasibleTol && target[t] == 0)
      {
        // Feasible without the margin: left alone (a sphere's triangles have none).
        sigma[t] = 0.5 * (loTol + hiTol);
        continue;
      }
      if (!update)
      {
        continue;
      }
      // sigma minimising the squared violations (piecewise quadratic): Newton from the
      // middle of the bounds.
      double sg = std::min(std::max(0.5 * (lo + hi), -reach[t]), reach[t]);
      for (int it = 0; it < 4; ++it)
      {
        double d1 = 0;
        double d2 = 0;
        for (std::uint32_t e = begin; e < end; ++e)
        {
          const double h = entries[e].H;
          const double viol = margin + 2 * sg * h - slack[e - begin];
          if (viol > 0)
          {
            d1 += 4 * h * viol;
            d2 += 8 * h * h;
          }
        }
        if (!(d2 > 0))
        {
          break;
        }
        sg = std::min(std::max(sg - d1 / d2, -reach[t]), reach[t]);
      }
      sigma[t] = sg;
      for (std::uint32_t e = begin; e < end; ++e)
      {
        const WeightEntry& c = entries[e];
        const double viol = margin + 2 * sg * c.H - slack[e - begin];
        if (!(viol > 0))
        {
          continue;
        }
        const double g = 2 * viol * inv;
        const double h = 2 * inv * inv;
        grad[c.Point] += g;
        hess[c.Point] += h;
        grad[c0] -= g * c.L0;
        hess[c0] += h * c.L0 * c.L0;
        grad[c1] -= g * c.L1;
        hess[c1] += h * c.L1 * c.L1;
        grad[c2] -= g * c.L2;
        hess[c2] += h * c.L2 * c.L2;
      }
    }
    if (pass == 0)
    {
      before = feasible;
    }
    if (!update)
    {
      after = feasible;
      break;
    }
    std::fill(moved.begin(), moved.end(), std::uint8_t(0));
    for (std::size_t i = 0; i < np; ++i)
    {
      if (!(hess[i] > 0) || !(bound[i] > 0))
      {
        continue;
      }
      const double rb = 2 * WeightPull / (bound[i] * bound[i]);
      const double step = (grad[i] + rb * weights[i]) / (hess[i] + rb);
      const double w = std::min(std::max(weights[i] - step, -bound[i]), bound[i]);
      moved[i] = w != weights[i];
      weights[i] = w;
    }
  }
}
} // namespace parallax
