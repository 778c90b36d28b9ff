// SPDX-License-Identifier: GPL-3.0-or-later
// Depth-buffer precision: the analytic resolution against the reference figures, and the
// measured z-fighting threshold in own framebuffers against the analysis.
#include "pxDepthPrecision.h"
#include "pxOffscreenWindow.h"

#include <vtkGenericOpenGLRenderWindow.h>

#include <gtest/gtest.h>

using namespace parallax;

TEST(DepthPrecision, AnalyticResolutionMatchesTheReferenceFigures)
{
  // ../shared/docs/references.md: n = 1 mm, f = 11 m: 16-bit 5.5 mm at 0.6 m and 61 mm at
  // 2 m; 24-bit 0.02 mm and 0.24 mm.
  EXPECT_NEAR(depthResolution(DepthFormat::Fixed16, 0.001, 11.0, 0.6), 5.5e-3, 0.05e-3);
  EXPECT_NEAR(depthResolution(DepthFormat::Fixed16, 0.001, 11.0, 2.0), 61e-3, 0.5e-3);
  EXPECT_NEAR(depthResolution(DepthFormat::Fixed24, 0.001, 11.0, 0.6), 0.02e-3, 0.002e-3);
  EXPECT_NEAR(depthResolution(DepthFormat::Fixed24, 0.001, 11.0, 2.0), 0.24e-3, 0.01e-3);
  // Float32 with the usual [0, 1] mapping: d is in [0.5, 1) here, spaced 2^-24 like 24 bits.
  EXPECT_NEAR(depthResolution(DepthFormat::Float32, 0.001, 11.0, 2.0) /
                depthResolution(DepthFormat::Fixed24, 0.001, 11.0, 2.0),
    1.0,
    1e-12);
  DepthFormat f;
  EXPECT_TRUE(parseDepthFormat("32f", f));
  EXPECT_EQ(f, DepthFormat::Float32);
  EXPECT_FALSE(parseDepthFormat("8", f));
}

TEST(DepthPrecision, SixteenBitThresholdFollowsTheFormulaAndTheNearPlane)
{
  OffscreenWindow window(256, 256);
  DepthPrecisionExperiment e(window.window());
  e.Format = DepthFormat::Fixed16;
  e.Far = 100.0;
  e.Distance = 2.0;
  double previous = 0.0;
  for (double n : { 1.0, 0.1, 0.01 })
  {
    e.Near = n;
    const double measured = e.threshold();
    const double analytic = depthResolution(e.Format, n, e.Far, e.Distance);
    EXPECT_GT(measured / analytic, 0.7) << "near " << n;
    EXPECT_LT(measured / analytic, 1.5) << "near " << n;
    if (previous > 0.0)
    {
      // A ten times nearer near plane: about ten times coarser depth (f >> n).
      EXPECT_GT(measured / previous, 7.0) << "near " << n;
      EXPECT_LT(measured / previous, 14.0) << "near " << n;
    }
    previous = measured;
  }
  // Resolved well above the threshold, fighting well below.
  e.Near = 0.1;
  const double dz = depthResolution(e.Format, e.Near, e.Far, e.Distance);
  EXPECT_LT(e.measure(3.0 * dz).BackFraction, 0.01);
  EXPECT_GT(e.measure(0.2 * dz).BackFraction, 0.5);
}

TEST(DepthPrecision, ResettingTheClippingRangeHidesTheNearPlane)
{
  // The earlier demo's puzzle: VTK's ResetCameraClippingRange (run by every interactor style)
  // replaces the near plane, so the threshold no longer depends on it.
  OffscreenWindow window(256, 256);
  DepthPrecisionExperiment e(window.window());
  e.Format = DepthFormat::Fixed16;
  e.ResetClippingRange = true;
  e.Near = 0.01;
  const double a = e.threshold();
  e.Near = 1.0;
  const double b = e.threshold();
  EXPECT_NEAR(a / b, 1.0, 0.25);
  EXPECT_LT(a, 0.01 * depthResolution(DepthFormat::Fixed16, 0.01, e.Far, e.Distance));
}
