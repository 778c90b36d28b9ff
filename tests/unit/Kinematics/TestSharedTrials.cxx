// SPDX-License-Identifier: GPL-3.0-or-later
// Segment fitting on the static/dynamic pairs of the shared data (read with
// readMarkerTrial): the OpenSim subject01 pair against the shared Kabsch vector of its first
// frame, and every frame against Eigen::umeyama (no scaling) as an independent solver.
#include "pxMarkerTrial.h"
#include "pxSegmentDefinition.h"
#include "pxSegmentFitter.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

using namespace parallax;

namespace
{
const std::string Mocap = std::string(PARALLAX_SHARED_DATA_DIR) + "/mocap";
const std::string Segments = std::string(PARALLAX_TEST_DATA_DIR) + "/Kinematics";

/** R from Eigen::umeyama on the valid markers of frame f; false if fewer than 3. */
bool umeyamaRotation(const MarkerTrial& trial,
  const SegmentModel& model,
  std::size_t f,
  Eigen::Matrix3d& r)
{
  std::vector<Eigen::Vector3d> src;
  std::vector<Eigen::Vector3d> dst;
  for (std::size_t m = 0; m < model.Definition.Markers.size(); ++m)
  {
    const std::size_t index = *trial.markerIndex(model.Definition.Markers[m]);
    if (trial.valid(f, index))
    {
      const float* y = trial.position(f, index);
      src.emplace_back(model.Local[m][0], model.Local[m][1], model.Local[m][2]);
      dst.emplace_back(y[0], y[1], y[2]);
    }
  }
  if (src.size() < 3)
  {
    return false;
  }
  Eigen::Matrix3Xd a(3, src.size());
  Eigen::Matrix3Xd b(3, dst.size());
  for (std::size_t i = 0; i < src.size(); ++i)
  {
    a.col(static_cast<Eigen::Index>(i)) = src[i];
    b.col(static_cast<Eigen::Index>(i)) = dst[i];
  }
  r = Eigen::umeyama(a, b, false).topLeftCorner<3, 3>();
  return true;
}

void compareWithUmeyama(const MarkerTrial& trial,
  const SegmentModel& model,
  const SegmentTrajectory& fit,
  std::size_t& compared)
{
  for (std::size_t f = 0; f < trial.Frames; ++f)
  {
    Eigen::Matrix3d r;
    const bool ok = umeyamaRotation(trial, model, f, r);
    ASSERT_EQ(ok, fit.Frames[f].Valid) << model.Definition.Name << " frame " << f;
    if (!ok || fit.Frames[f].Degenerate)
    {
      continue;
    }
    for (int i = 0; i < 9; ++i)
    {
      ASSERT_NEAR(fit.Frames[f].R[i], r(i / 3, i % 3), 1e-9)
        << model.Definition.Name << " frame " << f;
    }
    ++compared;
  }
}
} // namespace

TEST(SharedTrials, OpenSimSubject01)
{
  const std::string still = Mocap + "/opensim-models/subject01_static.trc";
  const std::string walk = Mocap + "/opensim-models/subject01_walk1.trc";
  const std::string vectors = Mocap + "/kabsch_vectors_public.json";
  if (!std::filesystem::exists(still) || !std::filesystem::exists(walk) ||
      !std::filesystem::exists(vectors))
  {
    GTEST_SKIP() << "shared data not found under " << Mocap;
  }
  const MarkerTrial s = readMarkerTrial(still);
  const MarkerTrial d = readMarkerTrial(walk);
  const SegmentSet set = SegmentSet::read(Segments + "/opensim_legs.segments.json");
  std::size_t compared = 0;
  for (const SegmentDefinition& def : set.Segments)
  {
    const SegmentModel model = SegmentModel::fromStatic(s, def, {}, still);
    const SegmentTrajectory fit = fitSegment(d, model, {}, walk);
    EXPECT_EQ(fit.validFrames(), d.Frames) << def.Name;
    compareWithUmeyama(d, model, fit, compared);
    if (def.Name == "r_thigh")
    {
      // The shared vector of this frame: x = static means minus their centroid (a different
      // p, the same R), y = the first row of the walk.
      std::ifstream in(vectors);
      std::stringstream text;
      text << in.rdbuf();
      const auto root = nlohmann::json::parse(
        std::regex_replace(text.str(), std::regex("([\\[,]\\s*)NaN"), "$1null"));
      for (const auto& c : root["cases"])
      {
        if (c["name"] != "opensim_subject01_R_thigh_walk1_frame1")
        {
          continue;
        }
        // TRC text parsed to float: agreement to the float precision of the coordinates.
        for (int i = 0; i < 9; ++i)
        {
          EXPECT_NEAR(fit.Frames[0].R[i], c["result"]["R"][i / 3][i % 3].get<double>(), 2e-6);
        }
        EXPECT_NEAR(fit.Frames[0].Rms, c["result"]["rms_residual"].get<double>(), 1e-4);
      }
    }
  }
  EXPECT_EQ(compared, 5 * d.Frames);
}

TEST(SharedTrials, BtkSample28StandingDynamic)
{
  const std::string still = Mocap + "/BTKData/standing.C3D";
  const std::string walk = Mocap + "/BTKData/dynamic.C3D";
  if (!std::filesystem::exists(still) || !std::filesystem::exists(walk))
  {
    GTEST_SKIP() << "shared data not found under " << Mocap;
  }
  const MarkerTrial s = readMarkerTrial(still);
  MarkerTrial d = readMarkerTrial(walk);
  ASSERT_EQ(d.Frames, 296u); // PROVENANCE: frames 1..296
  const SegmentSet set = SegmentSet::read(Segments + "/btk_sample28.segments.json");
  std::size_t compared = 0;
  std::size_t valid = 0;
  for (const SegmentDefinition& def : set.Segments)
  {
    const SegmentModel model = SegmentModel::fromStatic(s, def, {}, still);
    const SegmentTrajectory fit = fitSegment(d, model, {}, walk);
    compareWithUmeyama(d, model, fit, compared);
    valid += fit.validFrames();
    // The frame's rms is the root mean square of its per-marker residuals (unit weights).
    for (std::size_t f = 0; f < fit.Frames.size(); ++f)
    {
      if (!fit.Frames[f].Valid)
      {
        continue;
      }
      double sum = 0.0;
      for (std::size_t m = 0; m < fit.Markers; ++m)
      {
        const double r = fit.MarkerResiduals[f * fit.Markers + m];
        sum += std::isfinite(r) ? r * r : 0.0;
      }
      ASSERT_NEAR(fit.Frames[f].Rms, std::sqrt(sum / fit.Frames[f].MarkersUsed), 1e-9);
    }
  }
  EXPECT_GT(valid, 1000u);
  EXPECT_EQ(compared, valid);
}
