// SPDX-License-Identifier: GPL-3.0-or-later
// Rigid fits against the shared Kabsch vectors (numpy SVD, cross-checked with scipy's
// Rotation.align_vectors), against the SVD reference, and against identities of weighted
// least squares.
#include "pxRigidFit.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <vector>

namespace
{
using parallax::fitRigid;
using parallax::RigidFit;
using parallax::RigidFitMethod;
using parallax::RigidFitOptions;

const std::string VectorsFile =
  std::string(PARALLAX_SHARED_DATA_DIR) + "/mocap/kabsch_vectors_public.json";

std::vector<double> flatten(const nlohmann::json& rows)
{
  std::vector<double> out;
  for (const auto& row : rows)
  {
    for (const auto& v : row)
    {
      out.push_back(v.is_null() ? std::numeric_limits<double>::quiet_NaN() : v.get<double>());
    }
  }
  return out;
}

double det3(const std::array<double, 9>& r)
{
  return r[0] * (r[4] * r[8] - r[5] * r[7]) - r[1] * (r[3] * r[8] - r[5] * r[6]) +
         r[2] * (r[3] * r[7] - r[4] * r[6]);
}

double maxDiff(const std::array<double, 9>& a, const std::array<double, 9>& b)
{
  double m = 0.0;
  for (int i = 0; i < 9; ++i)
  {
    m = std::max(m, std::abs(a[i] - b[i]));
  }
  return m;
}

std::array<double, 9> randomRotation(std::mt19937& rng)
{
  std::normal_distribution<double> n(0.0, 1.0);
  double q[4] = { n(rng), n(rng), n(rng), n(rng) };
  const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double& v : q)
  {
    v /= len;
  }
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return { 1 - 2 * (y * y + z * z),
    2 * (x * y - w * z),
    2 * (x * z + w * y),
    2 * (x * y + w * z),
    1 - 2 * (x * x + z * z),
    2 * (y * z - w * x),
    2 * (x * z - w * y),
    2 * (y * z + w * x),
    1 - 2 * (x * x + y * y) };
}

std::vector<double> transform(const std::array<double, 9>& r,
  const std::array<double, 3>& p,
  const std::vector<double>& x)
{
  std::vector<double> y(x.size());
  for (std::size_t i = 0; i < x.size() / 3; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      y[3 * i + k] =
        r[3 * k] * x[3 * i] + r[3 * k + 1] * x[3 * i + 1] + r[3 * k + 2] * x[3 * i + 2] + p[k];
    }
  }
  return y;
}
} // namespace

TEST(RigidFit, SharedKabschVectors)
{
  std::ifstream in(VectorsFile);
  if (!in)
  {
    GTEST_SKIP() << "shared data not found: " << VectorsFile;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  // The file writes missing coordinates as the bare token NaN (Python's json); JSON has null.
  const std::string text = std::regex_replace(ss.str(), std::regex("([\\[,]\\s*)NaN"), "$1null");
  const nlohmann::json root = nlohmann::json::parse(text);
  ASSERT_EQ(root["cases"].size(), 5u);
  for (RigidFitMethod method : { RigidFitMethod::Fast, RigidFitMethod::Svd })
  {
    for (const auto& c : root["cases"])
    {
      SCOPED_TRACE(c["name"].get<std::string>());
      const std::vector<double> x = flatten(c["x_segment"]);
      const std::vector<double> y = flatten(c["y_lab"]);
      std::vector<double> w;
      if (!c["weights"].is_null())
      {
        w = c["weights"].get<std::vector<double>>();
      }
      const auto& expected = c["result"];
      RigidFitOptions options;
      options.Method = method;
      std::vector<double> residuals(x.size() / 3);
      const RigidFit fit = fitRigid(x.data(),
        y.data(),
        w.empty() ? nullptr : w.data(),
        x.size() / 3,
        options,
        residuals.data());
      ASSERT_TRUE(fit.Valid);
      EXPECT_EQ(fit.MarkersUsed, expected["n_used"].get<int>());
      EXPECT_NEAR(det3(fit.R), 1.0, 1e-12);
      const double ratio = expected["s2_over_s1"].get<double>();
      for (int i = 0; i < 3; ++i)
      {
        const double s = expected["singular_values"][i].get<double>();
        EXPECT_NEAR(fit.SingularValues[i], s, 1e-9 * expected["singular_values"][0].get<double>());
      }
      EXPECT_NEAR(fit.Rms, expected["rms_residual"].get<double>(), 1e-9);
      if (ratio < 1e-6)
      {
        // Collinear: the spin about the line is arbitrary; the frame must be flagged, and the
        // centroid still maps exactly.
        EXPECT_TRUE(fit.Degenerate);
        continue;
      }
      EXPECT_FALSE(fit.Degenerate);
      std::array<double, 9> r{};
      for (int i = 0; i < 9; ++i)
      {
        r[i] = expected["R"][i / 3][i % 3].get<double>();
      }
      EXPECT_LT(maxDiff(fit.R, r), 1e-12);
      for (int i = 0; i < 3; ++i)
      {
        EXPECT_NEAR(fit.p[i], expected["p"][i].get<double>(), 1e-9);
      }
      if (c.contains("R_true"))
      {
        std::array<double, 9> rt{};
        for (int i = 0; i < 9; ++i)
        {
          rt[i] = c["R_true"][i / 3][i % 3].get<double>();
        }
        EXPECT_LT(maxDiff(fit.R, rt), 1e-12);
      }
      // Per-marker residuals: NaN exactly for the unused (NaN) markers, and their weighted
      // mean square is rms^2.
      double sum = 0.0;
      int used = 0;
      for (std::size_t i = 0; i < residuals.size(); ++i)
      {
        EXPECT_EQ(std::isnan(residuals[i]), std::isnan(y[3 * i]));
        if (!std::isnan(residuals[i]))
        {
          sum += residuals[i] * residuals[i];
          ++used;
        }
      }
      EXPECT_NEAR(std::sqrt(sum / used), fit.Rms, 1e-12);
    }
  }
}

TEST(RigidFit, FastAgreesWithSvdOnRandomPoses)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(-150.0, 150.0);
  std::normal_distribution<double> noise(0.0, 1.0);
  RigidFitOptions fast;
  RigidFitOptions svd;
  svd.Method = RigidFitMethod::Svd;
  double worst = 0.0;
  for (int trial = 0; trial < 20000; ++trial)
  {
    const std::size_t n = 3 + trial % 4;
    std::vector<double> x(3 * n);
    for (double& v : x)
    {
      v = coord(rng);
    }
    const auto r = randomRotation(rng);
    const std::array<double, 3> p{ coord(rng) * 10, coord(rng) * 10, coord(rng) * 10 };
    std::vector<double> y = transform(r, p, x);
    const double sigma = (trial % 3) * 2.0; // 0, 2 and 4 mm of noise
    for (double& v : y)
    {
      v += sigma * noise(rng);
    }
    const RigidFit a = fitRigid(x.data(), y.data(), nullptr, n, fast);
    const RigidFit b = fitRigid(x.data(), y.data(), nullptr, n, svd);
    ASSERT_TRUE(a.Valid && b.Valid);
    worst = std::max(worst, maxDiff(a.R, b.R));
    ASSERT_NEAR(det3(a.R), 1.0, 1e-12);
    if (sigma == 0.0)
    {
      ASSERT_LT(maxDiff(a.R, r), 1e-9) << "trial " << trial;
    }
  }
  EXPECT_LT(worst, 1e-10);
}

TEST(RigidFit, IntegerWeightsEqualRepeatedMarkers)
{
  // Weight 2 on a marker is the same least-squares problem as listing it twice; weight 0 the
  // same as leaving it out. Independent of the implementation's weighting.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> coord(-100.0, 100.0);
  std::normal_distribution<double> noise(0.0, 3.0);
  for (int trial = 0; trial < 200; ++trial)
  {
    std::vector<double> x(15);
    for (double& v : x)
    {
      v = coord(rng);
    }
    std::vector<double> y = transform(randomRotation(rng), { 10, 20, 30 }, x);
    for (double& v : y)
    {
      v += noise(rng);
    }
    const std::vector<double> w{ 2, 1, 0, 3, 1 };
    const RigidFit weighted = fitRigid(x.data(), y.data(), w.data(), 5);
    std::vector<double> xr;
    std::vector<double> yr;
    for (int i = 0; i < 5; ++i)
    {
      for (int rep = 0; rep < w[i]; ++rep)
      {
        xr.insert(xr.end(), x.begin() + 3 * i, x.begin() + 3 * i + 3);
        yr.insert(yr.end(), y.begin() + 3 * i, y.begin() + 3 * i + 3);
      }
    }
    const RigidFit repeated = fitRigid(xr.data(), yr.data(), nullptr, xr.size() / 3);
    EXPECT_EQ(weighted.MarkersUsed, 4);
    EXPECT_LT(maxDiff(weighted.R, repeated.R), 1e-11);
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(weighted.p[k], repeated.p[k], 1e-9);
    }
    EXPECT_NEAR(weighted.Rms, repeated.Rms, 1e-9);
  }
}

TEST(RigidFit, TooFewMarkersIsInvalid)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> x{ 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  const std::vector<double> y{ 0, 0, 0, nan, nan, nan, 0, 1, 0, nan, 0, 1 };
  std::vector<double> residuals(4, 0.0);
  const RigidFit fit = fitRigid(x.data(), y.data(), nullptr, 4, {}, residuals.data());
  EXPECT_FALSE(fit.Valid);
  EXPECT_EQ(fit.MarkersUsed, 2);
  EXPECT_TRUE(std::isnan(fit.Rms));
  for (double r : residuals)
  {
    EXPECT_TRUE(std::isnan(r));
  }
  const std::vector<double> zeroWeight{ 1, 1, 0, 1 };
  const std::vector<double> y2{ 0, 0, 0, 1, 0, 0, 0, 1, 0, nan, 0, 1 };
  EXPECT_FALSE(fitRigid(x.data(), y2.data(), zeroWeight.data(), 4).Valid);
}

TEST(RigidFit, NearlyCollinearMarkersAreFlagged)
{
  // Markers along a line with 0.05 mm of scatter over 200 mm: s2/s1 is about 1e-4.
  const std::vector<double> x{ 0, 0, 0, 100, 0.05, 0, 200, 0, 0.05, 50, -0.05, 0 };
  std::mt19937 rng(1);
  const auto r = randomRotation(rng);
  const std::vector<double> y = transform(r, { 1, 2, 3 }, x);
  for (RigidFitMethod method : { RigidFitMethod::Fast, RigidFitMethod::Svd })
  {
    RigidFitOptions o;
    o.Method = method;
    const RigidFit fit = fitRigid(x.data(), y.data(), nullptr, 4, o);
    EXPECT_TRUE(fit.Valid);
    EXPECT_TRUE(fit.Degenerate);
    EXPECT_LT(fit.SingularValues[1] / fit.SingularValues[0], 1e-2);
    EXPECT_LT(fit.Rms, 1e-9);
  }
  // A well-spread triangle is not flagged.
  const std::vector<double> tri{ 0, 0, 0, 100, 0, 0, 0, 80, 0 };
  const std::vector<double> ytri = transform(r, { 1, 2, 3 }, tri);
  EXPECT_FALSE(fitRigid(tri.data(), ytri.data(), nullptr, 3).Degenerate);
}
