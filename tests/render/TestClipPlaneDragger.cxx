// SPDX-License-Identifier: GPL-3.0-or-later
// ClipPlaneDragger (vtkImplicitPlaneWidget2 for a user clipping plane): the plane through a
// point with a normal, the widget placed on the stored plane, and a drag reported as planes
// (every move, then the release).
#include "pxClipPlaneDragger.h"
#include "pxOffscreenWindow.h"

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace parallax;

TEST(ClipPlaneDragger, PlaneThroughAPointAndTheNearestPoint)
{
  const ClipPlane p = ClipPlaneDragger::through({ 1, 2, 3 }, { 0, 0, 2 });
  EXPECT_EQ(p.Normal, (Vec3{ 0, 0, 1 }));
  EXPECT_DOUBLE_EQ(p.D, -3.0);
  EXPECT_TRUE(p.Enabled);
  EXPECT_FALSE(ClipPlaneDragger::through({ 0, 0, 0 }, { 1, 0, 0 }, false).Enabled);
  // x + y >= 1 (not unit): the point of it nearest (2, 2, 5) is (0.5, 0.5, 5).
  ClipPlane q;
  q.Normal = { 1, 1, 0 };
  q.D = -1;
  const Vec3 f = ClipPlaneDragger::nearestPoint(q, { 2, 2, 5 });
  EXPECT_NEAR(f[0], 0.5, 1e-12);
  EXPECT_NEAR(f[1], 0.5, 1e-12);
  EXPECT_NEAR(f[2], 5.0, 1e-12);
  EXPECT_NEAR(q.value(f), 0.0, 1e-12);
}

TEST(ClipPlaneDragger, WidgetStartsOnThePlaneAndReportsTheDrag)
{
  OffscreenWindow window(200, 150);
  vtkNew<vtkRenderer> renderer;
  window.window()->AddRenderer(renderer);
  vtkNew<vtkGenericRenderWindowInteractor> interactor; // no X display needed
  interactor->SetRenderWindow(window.window());
  ClipPlaneDragger dragger;
  std::vector<std::pair<ClipPlane, bool>> reports;
  dragger.setCallback(
    [&](const ClipPlane& p, bool finished) { reports.emplace_back(p, finished); });
  // y >= 0.25 (normal (0, 2, 0), d = -0.5) in the box [-1, 1]^3: the widget's origin is the
  // plane's point nearest the centre, (0, 0.25, 0), its normal the unit normal.
  ClipPlane plane;
  plane.Normal = { 0, 2, 0 };
  plane.D = -0.5;
  const double bounds[6] = { -1, 1, -1, 1, -1, 1 };
  dragger.show(interactor, renderer, bounds, plane);
  ASSERT_TRUE(dragger.visible());
  const ClipPlane shown = dragger.plane();
  EXPECT_NEAR(shown.Normal[1], 1.0, 1e-12);
  EXPECT_NEAR(shown.D, -0.25, 1e-12);
  window.window()->Render(); // the widget draws
  dragger.dragTo({ 0.5, 0, 0 }, { -1, 0, 0 });
  ASSERT_EQ(reports.size(), 2u);
  EXPECT_FALSE(reports[0].second);
  EXPECT_TRUE(reports[1].second);
  const ClipPlane& moved = reports[1].first;
  EXPECT_NEAR(moved.Normal[0], -1.0, 1e-12);
  EXPECT_NEAR(moved.D, 0.5, 1e-12); // -x + 0.5 >= 0: x <= 0.5 is kept
  EXPECT_NEAR(moved.value({ 0.5, 0.3, -0.2 }), 0.0, 1e-12);
  // An edit elsewhere moves the widget without a report.
  dragger.setPlane(plane);
  EXPECT_EQ(reports.size(), 2u);
  EXPECT_NEAR(dragger.plane().D, -0.25, 1e-12);
  dragger.hide();
  EXPECT_FALSE(dragger.visible());
}
