// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxMarkerMatching.h"

#include "pxError.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace parallax
{
namespace
{
using Vec3 = std::array<double, 3>;
using Mat3 = std::array<double, 9>;

Mat3 multiply(const Mat3& a, const Mat3& b)
{
  Mat3 c{};
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      double s = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        s += a[static_cast<std::size_t>(3 * i + k)] * b[static_cast<std::size_t>(3 * k + j)];
      }
      c[static_cast<std::size_t>(3 * i + j)] = s;
    }
  }
  return c;
}

Mat3 transpose(const Mat3& a)
{
  return { a[0], a[3], a[6], a[1], a[4], a[7], a[2], a[5], a[8] };
}

/** E = [t]x R of the relative pose x_j = R x_i + t between two cameras. */
Mat3 essential(const Camera& ci, const Camera& cj)
{
  const Mat3 R = multiply(cj.R, transpose(ci.R));
  Vec3 t{};
  for (int r = 0; r < 3; ++r)
  {
    double s = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      s += R[static_cast<std::size_t>(3 * r + k)] * ci.t[static_cast<std::size_t>(k)];
    }
    t[static_cast<std::size_t>(r)] = cj.t[static_cast<std::size_t>(r)] - s;
  }
  const Mat3 tx{ 0, -t[2], t[1], t[2], 0, -t[0], -t[1], t[0], 0 };
  return multiply(tx, R);
}

double lineDistance(const Mat3& E,
  const std::array<double, 2>& ni,
  const std::array<double, 2>& nj,
  double focal)
{
  const Vec3 l{ E[0] * ni[0] + E[1] * ni[1] + E[2],
    E[3] * ni[0] + E[4] * ni[1] + E[5],
    E[6] * ni[0] + E[7] * ni[1] + E[8] };
  const double norm = std::hypot(l[0], l[1]);
  if (!(norm > 0.0))
  {
    return std::numeric_limits<double>::infinity();
  }
  return std::abs(l[0] * nj[0] + l[1] * nj[1] + l[2]) / norm * focal;
}

double focalOf(const Camera& c)
{
  return 0.5 * (c.K[0] + c.K[4]);
}

struct Hypothesis
{
  TriangulatedPoint Point;
  std::vector<int> Blobs;
  int Views = 0;
};
} // namespace

double epipolarDistance(const Camera& ci,
  const std::array<double, 2>& ui,
  const Camera& cj,
  const std::array<double, 2>& uj)
{
  return lineDistance(
    essential(ci, cj), ci.undistort(ui[0], ui[1]), cj.undistort(uj[0], uj[1]), focalOf(cj));
}

std::vector<ReconstructedMarker> reconstructMarkers(const std::vector<Camera>& cameras,
  const std::vector<std::vector<std::array<double, 2>>>& blobs,
  const MatchingOptions& options)
{
  const std::size_t m = cameras.size();
  if (blobs.size() != m)
  {
    throw Error("reconstruction",
      "blobs for " + std::to_string(blobs.size()) + " cameras, but " + std::to_string(m) +
        " cameras");
  }
  if (m < 2)
  {
    throw Error("reconstruction", "at least 2 cameras are needed");
  }
  if (!(options.Tolerance > 0.0))
  {
    throw Error("reconstruction", "the tolerance must be positive");
  }
  const int minViews = options.MinViews > 0 ? options.MinViews : (m >= 3 ? 3 : 2);
  if (minViews < 2 || static_cast<std::size_t>(minViews) > m)
  {
    throw Error("reconstruction",
      "min views must be between 2 and the number of cameras (" + std::to_string(m) + ")");
  }
  // Undistorted normalised coordinates of every blob.
  std::vector<std::vector<std::array<double, 2>>> normalised(m);
  for (std::size_t c = 0; c < m; ++c)
  {
    for (const auto& b : blobs[c])
    {
      normalised[c].push_back(cameras[c].undistort(b[0], b[1]));
    }
  }
  const double tol = options.Tolerance;
  std::vector<Hypothesis> hypotheses;
  for (std::size_t i = 0; i < m; ++i)
  {
    for (std::size_t j = i + 1; j < m; ++j)
    {
      const Mat3 E = essential(cameras[i], cameras[j]);
      const double focal = focalOf(cameras[j]);
      for (std::size_t a = 0; a < blobs[i].size(); ++a)
      {
        for (std::size_t b = 0; b < blobs[j].size(); ++b)
        {
          if (lineDistance(E, normalised[i][a], normalised[j][b], focal) > tol)
          {
            continue;
          }
          std::vector<ImageObservation> views = { { i, blobs[i][a][0], blobs[i][a][1] },
            { j, blobs[j][b][0], blobs[j][b][1] } };
          TriangulatedPoint p = triangulateDlt(cameras, views);
          if (!p.Valid || p.ReprojectionMax > tol)
          {
            continue;
          }
          Hypothesis h;
          h.Blobs.assign(m, -1);
          h.Blobs[i] = static_cast<int>(a);
          h.Blobs[j] = static_cast<int>(b);
          for (std::size_t k = 0; k < m; ++k)
          {
            if (k == i || k == j || !(cameras[k].toCamera(p.X)[2] > 0.0))
            {
              continue;
            }
            const auto uv = cameras[k].project(p.X);
            double best = tol;
            int chosen = -1;
            for (std::size_t c = 0; c < blobs[k].size(); ++c)
            {
              const double d = std::hypot(blobs[k][c][0] - uv[0], blobs[k][c][1] - uv[1]);
              if (d <= best)
              {
                best = d;
                chosen = static_cast<int>(c);
              }
            }
            if (chosen >= 0)
            {
              h.Blobs[k] = chosen;
              views.push_back({ k,
                blobs[k][static_cast<std::size_t>(chosen)][0],
                blobs[k][static_cast<std::size_t>(chosen)][1] });
            }
          }
          if (static_cast<int>(views.size()) < minViews)
          {
            continue;
          }
          if (views.size() > 2)
          {
            p = triangulateDlt(cameras, views);
            if (!p.Valid || p.ReprojectionMax > tol)
            {
              continue;
            }
          }
          h.Point = p;
          h.Views = static_cast<int>(views.size());
          hypotheses.push_back(std::move(h));
        }
      }
    }
  }
  std::sort(hypotheses.begin(),
    hypotheses.end(),
    [](const Hypothesis& x, const Hypothesis& y)
    {
      return x.Views != y.Views ? x.Views > y.Views
                                : x.Point.ReprojectionRms < y.Point.ReprojectionRms;
    });
  std::vector<std::vector<bool>> used(m);
  for (std::size_t c = 0; c < m; ++c)
  {
    used[c].assign(blobs[c].size(), false);
  }
  std::vector<ReconstructedMarker> out;
  for (const Hypothesis& h : hypotheses)
  {
    bool free = true;
    for (std::size_t c = 0; c < m && free; ++c)
    {
      free = h.Blobs[c] < 0 || !used[c][static_cast<std::size_t>(h.Blobs[c])];
    }
    if (!free)
    {
      continue;
    }
    for (std::size_t c = 0; c < m; ++c)
    {
      if (h.Blobs[c] >= 0)
      {
        used[c][static_cast<std::size_t>(h.Blobs[c])] = true;
      }
    }
    // Two views only: is another hypothesis using one of the same blobs (a rival pairing)?
    bool rival = false;
    if (h.Views == 2)
    {
      for (const Hypothesis& o : hypotheses)
      {
        if (&o == &h)
        {
          continue;
        }
        bool shares = false;
        for (std::size_t c = 0; c < m; ++c)
        {
          shares = shares || (h.Blobs[c] >= 0 && o.Blobs[c] == h.Blobs[c]);
        }
        if (shares && o.Blobs != h.Blobs)
        {
          rival = true;
          break;
        }
      }
    }
    out.push_back({ h.Point, h.Blobs, rival });
  }
  std::sort(out.begin(),
    out.end(),
    [](const ReconstructedMarker& x, const ReconstructedMarker& y)
    { return x.Point.X < y.Point.X; });
  return out;
}
} // namespace parallax
