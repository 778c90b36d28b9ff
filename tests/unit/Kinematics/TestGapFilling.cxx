// SPDX-License-Identifier: GPL-3.0-or-later
// Gap filling: rigid-body fill from the segment fit and natural cubic splines.
#include "KinematicsTestUtilities.h"

#include "pxError.h"
#include "pxGapFilling.h"
#include "pxSegmentDefinition.h"
#include "pxSegmentFitter.h"

#include <gtest/gtest.h>

using namespace parallax;

TEST(GapFilling, RigidFillRecoversTheTruePosition)
{
  const MarkerTrial still = kintest::makeTrial(1, true);
  const MarkerTrial truth = kintest::makeTrial(40, false);
  MarkerTrial walk = truth;
  for (std::size_t f = 5; f < 15; ++f)
  {
    kintest::removeSample(walk, f, 2);
  }
  kintest::removeSample(walk, 30, 0);
  kintest::removeSample(walk, 30, 1); // two of four missing: no fill possible in frame 30
  const SegmentSet set = SegmentSet::parse(
    R"({"segments": [{"name": "thigh", "markers": ["T1", "T2", "T3", "T4"]}]})", "s.json");
  const SegmentModel model = SegmentModel::fromStatic(still, set.Segments[0]);
  EXPECT_EQ(fillGapsRigid(walk, model), 10u);
  ASSERT_EQ(walk.Filled.size(), walk.Frames * walk.markerCount());
  for (std::size_t f = 5; f < 15; ++f)
  {
    EXPECT_EQ(walk.Filled[f * walk.markerCount() + 2], 1);
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(walk.position(f, 2)[k], truth.position(f, 2)[k], 1e-3);
    }
  }
  EXPECT_EQ(walk.Filled[4 * walk.markerCount() + 2], 0);
  EXPECT_FALSE(walk.valid(30, 0));
  EXPECT_EQ(walk.Filled[30 * walk.markerCount()], 0);
}

TEST(GapFilling, SplineIsExactForLinearMotionAndBoundedByMaxGap)
{
  MarkerTrial trial;
  trial.Labels = { "A", "B" };
  trial.Rate = 100.0;
  trial.resize(60, 2);
  for (std::size_t f = 0; f < 60; ++f)
  {
    const double t = static_cast<double>(f);
    float* a = trial.position(f, 0);
    a[0] = static_cast<float>(2.0 * t + 1.0);
    a[1] = static_cast<float>(-0.5 * t);
    a[2] = 7.0f;
    float* b = trial.position(f, 1);
    b[0] = static_cast<float>(100.0 * std::sin(0.1 * t));
    b[1] = static_cast<float>(100.0 * std::cos(0.1 * t));
    b[2] = static_cast<float>(0.05 * t * t);
  }
  const MarkerTrial truth = trial;
  for (std::size_t f = 10; f < 15; ++f) // gap of 5
  {
    kintest::removeSample(trial, f, 0);
    kintest::removeSample(trial, f, 1);
  }
  for (std::size_t f = 30; f < 42; ++f) // gap of 12: longer than the maximum
  {
    kintest::removeSample(trial, f, 0);
  }
  kintest::removeSample(trial, 59, 1); // at the end: no sample after it
  EXPECT_EQ(fillGapsSpline(trial, 10), 10u);
  for (std::size_t f = 10; f < 15; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      // A natural cubic spline reproduces a straight line exactly.
      EXPECT_NEAR(trial.position(f, 0)[k], truth.position(f, 0)[k], 1e-4);
      // Smooth motion: the cubic interpolation bound 5 h^4 max|f''''| / 384 with h = 6 frames
      // and f'''' = 100 mm * 0.1^4 is 0.17 mm.
      EXPECT_NEAR(trial.position(f, 1)[k], truth.position(f, 1)[k], 0.17);
    }
    EXPECT_EQ(trial.Filled[f * 2], 1);
    EXPECT_EQ(trial.Filled[f * 2 + 1], 1);
  }
  for (std::size_t f = 30; f < 42; ++f)
  {
    EXPECT_FALSE(trial.valid(f, 0));
  }
  EXPECT_FALSE(trial.valid(59, 1));
  EXPECT_EQ(trial.Filled[0], 0);
  EXPECT_THROW(fillGapsSpline(trial, 10, { "C" }), Error);
}
