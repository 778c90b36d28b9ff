// SPDX-License-Identifier: GPL-3.0-or-later
// Segment fitting on synthetic trials with known motion, noise and missing markers; segment
// definition files; joint angles.
#include "KinematicsTestUtilities.h"

#include "pxError.h"
#include "pxSegmentDefinition.h"
#include "pxSegmentFitter.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
using namespace parallax;

SegmentSet definitions()
{
  return SegmentSet::parse(R"({"segments": [
      {"name": "thigh", "markers": ["T1", "T2", "T3", "T4"]},
      {"name": "shank", "markers": ["S1", "S2", "S3"], "weights": [1, 1, 1]}],
    "joints": [{"name": "knee", "proximal": "thigh", "distal": "shank", "sequence": "XYZ"}]})",
    "test.json");
}

double maxDiff(const Rotation3& a, const Rotation3& b)
{
  double m = 0.0;
  for (int i = 0; i < 9; ++i)
  {
    m = std::max(m, std::abs(a[i] - b[i]));
  }
  return m;
}
} // namespace

TEST(SegmentFitter, ReferenceIsStaticMeanInLabFrame)
{
  const MarkerTrial still = kintest::makeTrial(20, true, 0.3, 5);
  const SegmentSet set = definitions();
  const SegmentModel thigh = SegmentModel::fromStatic(still, set.Segments[0]);
  ASSERT_EQ(thigh.Local.size(), 4u);
  // x_i = mean of marker i over the frames (R_ref = I, p_ref = 0).
  for (std::size_t m = 0; m < 4; ++m)
  {
    for (int k = 0; k < 3; ++k)
    {
      double mean = 0.0;
      for (std::size_t f = 0; f < still.Frames; ++f)
      {
        mean += still.position(f, m)[k];
      }
      EXPECT_NEAR(thigh.Local[m][k], mean / 20.0, 1e-9);
    }
  }
  // The segment frame coincides with the lab frame at the static trial.
  const SegmentTrajectory fit = fitSegment(still, thigh);
  for (const RigidFit& f : fit.Frames)
  {
    EXPECT_LT(maxDiff(f.R, { 1, 0, 0, 0, 1, 0, 0, 0, 1 }), 0.01);
  }
}

TEST(SegmentFitter, GivenReferencePoseAndFrame)
{
  // Static markers placed at y_ref = R_ref x + p_ref: with that R_ref, p_ref the local
  // coordinates are x again, and the static pose is (R_ref, p_ref).
  const Rotation3 rref = cardanRotation({ 10, -20, 35 }, CardanSequence::parse("ZYX"));
  const std::array<double, 3> pref{ 100, 200, 300 };
  MarkerTrial still = kintest::makeTrial(3, true);
  for (std::size_t f = 0; f < 3; ++f)
  {
    for (std::size_t m = 0; m < 4; ++m)
    {
      const auto x = kintest::thighLocal()[m];
      const auto y = kintest::apply(rref, pref, x);
      for (int k = 0; k < 3; ++k)
      {
        still.position(f, m)[k] = static_cast<float>(y[k] + (f == 1 ? 0.0 : 50.0));
      }
    }
  }
  ReferenceOptions options;
  options.R = rref;
  options.p = pref;
  options.Frame = 1;
  const SegmentModel thigh = SegmentModel::fromStatic(still, definitions().Segments[0], options);
  for (std::size_t m = 0; m < 4; ++m)
  {
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(thigh.Local[m][k], kintest::thighLocal()[m][k], 1e-4);
    }
  }
  options.Frame = 3;
  EXPECT_THROW(SegmentModel::fromStatic(still, definitions().Segments[0], options), Error);
  options.Frame.reset();
  options.R = { 1, 0, 0, 0, 1, 0, 0, 0, -1 };
  EXPECT_THROW(SegmentModel::fromStatic(still, definitions().Segments[0], options), Error);
}

TEST(SegmentFitter, RecoversKnownMotionAndJointAngles)
{
  const MarkerTrial still = kintest::makeTrial(1, true);
  const MarkerTrial walk = kintest::makeTrial(300, false);
  const SegmentSet set = definitions();
  const SegmentTrajectory thigh =
    fitSegment(walk, SegmentModel::fromStatic(still, set.Segments[0]));
  const SegmentTrajectory shank =
    fitSegment(walk, SegmentModel::fromStatic(still, set.Segments[1]));
  const auto xyz = CardanSequence::parse("XYZ");
  for (std::size_t f = 0; f < walk.Frames; ++f)
  {
    const kintest::Motion m = kintest::thighMotion(f);
    const RigidFit& a = thigh.Frames[f];
    ASSERT_TRUE(a.Valid);
    EXPECT_FALSE(a.Degenerate);
    EXPECT_EQ(a.MarkersUsed, 4);
    // Positions are stored as float (about 6e-5 mm at 1 m), so 1e-3 mm / 1e-6 rad.
    EXPECT_LT(maxDiff(a.R, cardanRotation(m.Angles, xyz)), 2e-6);
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(a.p[k], m.Position[k], 1e-3);
    }
    EXPECT_LT(a.Rms, 1e-3);
    ASSERT_TRUE(shank.Frames[f].Valid);
    EXPECT_EQ(shank.Frames[f].MarkersUsed, 3);
  }
  const auto angles = jointAngles(thigh, shank, xyz);
  for (std::size_t f = 0; f < walk.Frames; ++f)
  {
    const auto expected = kintest::kneeAngles(f);
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(angles[f][k], expected[k], 1e-3) << "frame " << f;
    }
  }
}

TEST(SegmentFitter, MissingMarkers)
{
  const MarkerTrial still = kintest::makeTrial(1, true);
  MarkerTrial walk = kintest::makeTrial(50, false);
  kintest::removeSample(walk, 10, 1); // thigh keeps 3
  kintest::removeSample(walk, 20, 0); // thigh keeps 3
  kintest::removeSample(walk, 20, 2); // ... then 2: invalid
  kintest::removeSample(walk, 30, 5); // shank keeps 2: invalid
  const SegmentSet set = definitions();
  const SegmentTrajectory thigh =
    fitSegment(walk, SegmentModel::fromStatic(still, set.Segments[0]));
  const SegmentTrajectory shank =
    fitSegment(walk, SegmentModel::fromStatic(still, set.Segments[1]));
  const auto xyz = CardanSequence::parse("XYZ");
  ASSERT_TRUE(thigh.Frames[10].Valid);
  EXPECT_EQ(thigh.Frames[10].MarkersUsed, 3);
  EXPECT_LT(
    maxDiff(thigh.Frames[10].R, cardanRotation(kintest::thighMotion(10).Angles, xyz)), 2e-6);
  EXPECT_TRUE(std::isnan(thigh.MarkerResiduals[10 * 4 + 1]));
  EXPECT_FALSE(thigh.Frames[20].Valid);
  EXPECT_EQ(thigh.Frames[20].MarkersUsed, 2);
  EXPECT_FALSE(shank.Frames[30].Valid);
  EXPECT_EQ(thigh.validFrames(), 49u);
  EXPECT_EQ(shank.validFrames(), 49u);
  const auto angles = jointAngles(thigh, shank, xyz);
  EXPECT_TRUE(std::isnan(angles[20][0]));
  EXPECT_TRUE(std::isnan(angles[30][0]));
  EXPECT_FALSE(std::isnan(angles[10][0]));
}

TEST(SegmentFitter, NoiseGivesTheExpectedResidual)
{
  // With isotropic noise sigma on n markers and 6 fitted parameters, the expected sum of
  // squared residuals is (3n - 6) sigma^2 (to first order), so E[rms^2] = (3n - 6) / n sigma^2.
  const double sigma = 0.5;
  const MarkerTrial still = kintest::makeTrial(1, true);
  const MarkerTrial walk = kintest::makeTrial(4000, false, sigma, 11);
  const SegmentSet set = definitions();
  const SegmentModel thighModel = SegmentModel::fromStatic(still, set.Segments[0]);
  const SegmentTrajectory thigh = fitSegment(walk, thighModel);
  double meanSquare = 0.0;
  double worstAngle = 0.0;
  const auto xyz = CardanSequence::parse("XYZ");
  for (std::size_t f = 0; f < walk.Frames; ++f)
  {
    meanSquare += thigh.Frames[f].Rms * thigh.Frames[f].Rms;
    const Rotation3 rel =
      relativeRotation(cardanRotation(kintest::thighMotion(f).Angles, xyz), thigh.Frames[f].R);
    const double cosAngle = std::clamp((rel[0] + rel[4] + rel[8] - 1.0) / 2.0, -1.0, 1.0);
    worstAngle = std::max(worstAngle, std::acos(cosAngle) * 180.0 / 3.14159265358979);
  }
  meanSquare /= static_cast<double>(walk.Frames);
  const double expected = (3.0 * 4 - 6.0) / 4.0 * sigma * sigma;
  EXPECT_NEAR(meanSquare, expected, 0.05 * expected);
  // Rotation error of a ~100 mm cluster with 0.5 mm noise: well under 2 degrees.
  EXPECT_LT(worstAngle, 2.0);
  // Per-marker RMS over the trial follows the same statistics per marker.
  for (double r : thigh.markerRms())
  {
    EXPECT_GT(r, 0.2 * sigma);
    EXPECT_LT(r, 1.5 * sigma);
  }
}

TEST(SegmentFitter, ResidualPointsAtTheMovedMarker)
{
  const MarkerTrial still = kintest::makeTrial(1, true);
  MarkerTrial walk = kintest::makeTrial(10, false);
  for (std::size_t f = 0; f < walk.Frames; ++f)
  {
    walk.position(f, 3)[2] += 8.0f; // skin artefact on T4
  }
  const SegmentTrajectory thigh =
    fitSegment(walk, SegmentModel::fromStatic(still, definitions().Segments[0]));
  const auto rms = thigh.markerRms();
  EXPECT_GT(rms[3], rms[0]);
  EXPECT_GT(rms[3], rms[1]);
  EXPECT_GT(rms[3], rms[2]);
  EXPECT_GT(thigh.Frames[0].Rms, 1.0);
}

TEST(SegmentFitter, UnitsAreConverted)
{
  const MarkerTrial still = kintest::makeTrial(1, true);
  MarkerTrial walk = kintest::makeTrial(5, false);
  for (float& v : walk.Positions)
  {
    v /= 1000.0f;
  }
  walk.Units = "m";
  const SegmentTrajectory thigh =
    fitSegment(walk, SegmentModel::fromStatic(still, definitions().Segments[0]));
  EXPECT_NEAR(thigh.Frames[2].p[0], kintest::thighMotion(2).Position[0] / 1000.0, 1e-6);
  EXPECT_LT(thigh.Frames[2].Rms, 1e-6);
}

TEST(SegmentFitter, ErrorsNameTheProblem)
{
  MarkerTrial trial = kintest::makeTrial(2, true);
  trial.Labels[2] = "XX";
  try
  {
    SegmentModel::fromStatic(trial, definitions().Segments[0], {}, "static.trc");
    FAIL() << "expected an error";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("static.trc"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("'T3'"), std::string::npos);
  }
  MarkerTrial empty = kintest::makeTrial(2, true);
  kintest::removeSample(empty, 0, 0);
  kintest::removeSample(empty, 1, 0);
  EXPECT_THROW(SegmentModel::fromStatic(empty, definitions().Segments[0]), Error);
}

TEST(SegmentDefinition, ParsesAndRejects)
{
  const SegmentSet set = definitions();
  ASSERT_EQ(set.Segments.size(), 2u);
  EXPECT_EQ(set.Segments[0].Weights, std::vector<double>(4, 1.0));
  ASSERT_EQ(set.Joints.size(), 1u);
  EXPECT_EQ(set.Joints[0].Distal, "shank");
  EXPECT_NE(set.find("shank"), nullptr);
  EXPECT_EQ(set.find("foot"), nullptr);
  const char* bad[] = {
    "not json",
    R"({"segments": []})",
    R"({"segments": [{"name": "a", "markers": ["A", "B"]}]})",
    R"({"segments": [{"name": "a", "markers": ["A", "B", "A"]}]})",
    R"({"segments": [{"name": "a", "markers": ["A", "B", "C"], "weights": [1, -1, 1]}]})",
    R"({"segments": [{"name": "a", "markers": ["A", "B", "C"], "weights": [1, 1]}]})",
    R"({"segments": [{"name": "a", "markers": ["A", "B", "C"]}, {"name": "a", "markers": ["A", "B", "C"]}]})",
    R"({"segments": [{"name": "a", "markers": ["A", "B", "C"]}], "joints": [{"name": "j", "proximal": "a", "distal": "b"}]})",
    R"({"segments": [{"name": "a", "markers": ["A", "B", "C"]}], "joints": [{"name": "j", "proximal": "a", "distal": "a", "sequence": "ZXZ"}]})",
  };
  for (const char* text : bad)
  {
    SCOPED_TRACE(text);
    try
    {
      SegmentSet::parse(text, "seg.json");
      FAIL() << "expected an error";
    }
    catch (const Error& e)
    {
      EXPECT_EQ(e.subject(), "seg.json");
    }
  }
  EXPECT_THROW(SegmentSet::read("/no/such/segments.json"), Error);
}
