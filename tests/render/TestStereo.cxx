// SPDX-License-Identifier: GPL-3.0-or-later
// vtkPxStereoPass through OSMesa: every stereo mode against a baseline, the composites against
// the single-eye images they are made of, and the eye's camera against the projection math.
#include "pxError.h"
#include "pxHeadlessRenderer.h"
#include "pxImageComparison.h"
#include "pxOffAxisProjection.h"
#include "pxRayPicker.h"
#include "pxSceneFile.h"
#include "pxStereoMode.h"
#include "vtkPxStereoPass.h"

#include <vtkActor.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace parallax;

namespace
{
DisplayConfiguration monitor()
{
  return DisplayConfiguration::load(
    std::string(PARALLAX_SOURCE_DIR) + "/data/displays/monitor.json");
}

const unsigned char* pixel(vtkImageData* img, int x, int yFromTop)
{
  int d[3];
  img->GetDimensions(d);
  return static_cast<unsigned char*>(img->GetScalarPointer(x, d[1] - 1 - yFromTop, 0));
}

/** A small white ball at a room position, on black; world = room (no fitting). */
Scene ball(const Vec3& at, double radius = 0.01)
{
  Scene s;
  s.Back.Gradient = false;
  s.Back.Bottom = s.Back.Top = { 0, 0, 0 };
  Node n;
  n.Name = "ball";
  n.Object.Type = ObjectSpec::Kind::Source;
  n.Object.Source = "sphere";
  n.Object.Params["radius"] = { radius };
  n.Xform.Translate = at;
  n.Look.Color = { 1, 1, 1 };
  n.Look.Specular = 0.0;
  s.add(n);
  return s;
}

ViewerOptions options(StereoMode mode, int w, int h)
{
  ViewerOptions o;
  o.Display = monitor();
  o.Head.Position = { 0.05, 0.02, 0.6 };
  o.Mode = mode;
  o.EyeWidth = w;
  o.EyeHeight = h;
  return o;
}

/** Centroid (x from the left, y from the top) of the pixels brighter than 40. */
std::pair<double, double> centroid(vtkImageData* img, int x0, int x1)
{
  int d[3];
  img->GetDimensions(d);
  double sx = 0, sy = 0, n = 0;
  for (int y = 0; y < d[1]; ++y)
  {
    for (int x = x0; x < x1; ++x)
    {
      const unsigned char* p = pixel(img, x, y);
      const double v = p[0] + p[1] + p[2];
      if (v > 120)
      {
        sx += x + 0.5;
        sy += y + 0.5;
        ++n;
      }
    }
  }
  return { n ? sx / n : -1, n ? sy / n : -1 };
}

class Stereo : public ::testing::Test
{
protected:
  vtkSmartPointer<vtkImageData> one(const Scene& s, const ViewerOptions& o)
  {
    auto images = this->R.renderViewerCentred(s, o);
    EXPECT_EQ(images.size(), o.Display.Screens.size());
    EXPECT_TRUE(images.front().Skipped.empty()) << images.front().Skipped;
    return images.front().Image;
  }
  HeadlessRenderer R;
};
} // namespace

TEST_F(Stereo, EveryModeMatchesItsBaseline)
{
  const Scene demo = SceneFile::load(PARALLAX_DEMO_SCENE);
  for (StereoMode mode : allStereoModes())
  {
    auto o = options(mode, 192, 108);
    auto image = this->one(demo, o);
    const auto cmp = ImageComparison::compare(image, std::string("stereo_") + stereoModeName(mode));
    EXPECT_TRUE(cmp.Passed) << stereoModeName(mode) << ": " << cmp.Message;
  }
}

TEST_F(Stereo, CompositesAreMadeOfTheEyeImages)
{
  const Scene demo = SceneFile::load(PARALLAX_DEMO_SCENE);
  const int w = 96, h = 54;
  auto left = this->one(demo, options(StereoMode::Left, w, h));
  auto right = this->one(demo, options(StereoMode::Right, w, h));
  auto sbs = this->one(demo, options(StereoMode::SideBySide, w, h));
  auto anaglyph = this->one(demo, options(StereoMode::AnaglyphRedCyan, w, h));
  auto redGreen = this->one(demo, options(StereoMode::AnaglyphRedGreen, w, h));
  auto rows = this->one(demo, options(StereoMode::RowInterlaced, w, h));
  auto cols = this->one(demo, options(StereoMode::ColumnInterlaced, w, h));
  auto checker = this->one(demo, options(StereoMode::Checkerboard, w, h));
  int d[3];
  sbs->GetDimensions(d);
  ASSERT_EQ(d[0], 2 * w);
  int differ = 0;
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const unsigned char *l = pixel(left, x, y), *r = pixel(right, x, y);
      differ += (l[0] != r[0] || l[1] != r[1] || l[2] != r[2]);
      for (int c = 0; c < 3; ++c)
      {
        ASSERT_EQ(pixel(sbs, x, y)[c], l[c]) << "side-by-side left half at " << x << "," << y;
        ASSERT_EQ(pixel(sbs, x + w, y)[c], r[c]) << "side-by-side right half";
      }
      ASSERT_EQ(pixel(anaglyph, x, y)[0], l[0]) << "anaglyph red is the left eye";
      ASSERT_EQ(pixel(anaglyph, x, y)[1], r[1]) << "anaglyph green is the right eye";
      ASSERT_EQ(pixel(anaglyph, x, y)[2], r[2]) << "anaglyph blue is the right eye";
      const double lumaL = 0.299 * l[0] + 0.587 * l[1] + 0.114 * l[2];
      const double lumaR = 0.299 * r[0] + 0.587 * r[1] + 0.114 * r[2];
      ASSERT_NEAR(pixel(redGreen, x, y)[0], lumaL, 1.01) << "red-green: red is the left grey";
      ASSERT_NEAR(pixel(redGreen, x, y)[1], lumaR, 1.01) << "red-green: green is the right grey";
      ASSERT_EQ(pixel(redGreen, x, y)[2], 0);
      const unsigned char* rowSource = (y % 2 == 0) ? l : r;
      const unsigned char* colSource = (x % 2 == 0) ? l : r;
      const unsigned char* checkSource = ((x + y) % 2 == 0) ? l : r;
      for (int c = 0; c < 3; ++c)
      {
        ASSERT_EQ(pixel(rows, x, y)[c], rowSource[c]) << "row " << y;
        ASSERT_EQ(pixel(cols, x, y)[c], colSource[c]) << "column " << x;
        ASSERT_EQ(pixel(checker, x, y)[c], checkSource[c]) << x << "," << y;
      }
    }
  }
  EXPECT_GT(differ, 50) << "the two eyes must see different images";
}

TEST_F(Stereo, TheEyeCameraMatchesTheProjectionMath)
{
  // A ball behind the screen; where it appears for each eye must be where Kooima's matrices
  // put it (NDC to pixels), for several head positions.
  const Vec3 at{ 0.08, 0.04, -0.15 };
  const int w = 320, h = 180;
  for (const Vec3& head :
    { Vec3{ 0.0, 0.0, 0.6 }, Vec3{ 0.2, 0.1, 0.5 }, Vec3{ -0.25, -0.05, 0.8 } })
  {
    for (StereoMode mode : { StereoMode::Left, StereoMode::Right })
    {
      auto o = options(mode, w, h);
      o.Head.Position = head;
      o.FitToDisplay = false;
      auto image = this->one(ball(at), o);
      const Eye eye = mode == StereoMode::Left ? Eye::Left : Eye::Right;
      const auto p = OffAxisProjection::kooima(
        o.Display.Screens[0], o.Head.eye(eye, o.Display.Ipd), o.Display.Near, o.Display.Far);
      const Vec3 ndc = p.ndc(at);
      const double ex = (ndc[0] + 1) / 2 * w, ey = (1 - ndc[1]) / 2 * h;
      const auto [cx, cy] = centroid(image, 0, w);
      EXPECT_NEAR(cx, ex, 0.75) << "head " << head[0] << "," << head[1] << "," << head[2];
      EXPECT_NEAR(cy, ey, 0.75);
    }
  }
}

TEST_F(Stereo, PointsOnTheScreenHaveZeroParallax)
{
  // A ball centred on the screen plane appears at the same place for both eyes; one behind
  // it is uncrossed (right image further right).
  const int w = 320, h = 180;
  auto onPlane = ball({ 0.05, 0.0, 0.0 });
  auto behind = ball({ 0.05, 0.0, -0.3 });
  auto o = options(StereoMode::SideBySide, w, h);
  o.FitToDisplay = false;
  auto a = this->one(onPlane, o);
  auto b = this->one(behind, o);
  const auto la = centroid(a, 0, w), ra = centroid(a, w, 2 * w);
  EXPECT_NEAR(la.first, ra.first - w, 0.75);
  const auto lb = centroid(b, 0, w), rb = centroid(b, w, 2 * w);
  EXPECT_GT(rb.first - w, lb.first + 2.0);
}

TEST_F(Stereo, EyeBehindTheScreenSkipsIt)
{
  auto o = options(StereoMode::Mono, 64, 36);
  o.Head.Position = { 0, 0, -0.5 };
  const auto images = this->R.renderViewerCentred(ball({ 0, 0, 0 }), o);
  ASSERT_EQ(images.size(), 1u);
  EXPECT_FALSE(images[0].Skipped.empty());
  EXPECT_THROW(HeadlessRenderer::tile(images), Error);
}

TEST_F(Stereo, CaveTilesAllWalls)
{
  ViewerOptions o;
  o.Display =
    DisplayConfiguration::load(std::string(PARALLAX_SOURCE_DIR) + "/data/displays/cave4.json");
  o.Head.Position = { 0.0, 1.7, 0.3 };
  o.EyeWidth = 96;
  o.EyeHeight = 96;
  const auto images = this->R.renderViewerCentred(SceneFile::load(PARALLAX_DEMO_SCENE), o);
  ASSERT_EQ(images.size(), 4u);
  auto tiled = HeadlessRenderer::tile(images);
  int d[3];
  tiled->GetDimensions(d);
  EXPECT_EQ(d[0], 2 * 96);
  EXPECT_EQ(d[1], 2 * 96);
  const auto cmp = ImageComparison::compare(tiled, "stereo_cave4_tiled");
  EXPECT_TRUE(cmp.Passed) << cmp.Message;
}

// Picking in viewer-centred views: the pass's line of sight through an image point runs from
// the eye through the physical screen point, back through the navigation, and the ray picker
// finds the nearest actor on it. Checked against Kooima's projection of a known ball (its
// image point must give a ray through the ball's centre) with a navigation that scales and
// moves the world, for mono and both halves of side-by-side.
TEST(StereoPick, RayThroughTheImagePointHitsWhatIsThere)
{
  parallax::Screen screen; // the default 0.52 x 0.32 m monitor at z = 0
  parallax::HeadPose head;
  head.Position = { 0.07, 0.02, 0.55 };
  const double ipd = 0.064;
  // World to room: scale 0.1, then 0.2 m behind the screen and a little to the left.
  vtkNew<vtkMatrix4x4> navigation;
  for (int k = 0; k < 3; ++k)
  {
    navigation->SetElement(k, k, 0.1);
  }
  navigation->SetElement(0, 3, -0.05);
  navigation->SetElement(2, 3, -0.2);
  const parallax::Transform toRoom = parallax::Transform::fromVtk(navigation);

  vtkNew<vtkSphereSource> sphere; // world: centre (0.4, -0.3, 0.5), radius 0.5
  sphere->SetCenter(0.4, -0.3, 0.5);
  sphere->SetRadius(0.5);
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(48);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  mapper->Update();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);

  vtkNew<vtkPxStereoPass> pass;
  pass->SetScreen(screen);
  pass->SetHeadPose(head);
  pass->SetIpd(ipd);
  pass->SetNavigation(navigation);
  parallax::RayPicker picker;
  const parallax::Vec3 centre{ 0.4, -0.3, 0.5 };
  struct Case
  {
    parallax::StereoMode Mode;
    parallax::Eye Eye;
    double U0, U1; // the eye's part of the image
  };
  for (const Case& c : { Case{ parallax::StereoMode::Mono, parallax::Eye::Centre, 0.0, 1.0 },
         Case{ parallax::StereoMode::SideBySide, parallax::Eye::Left, 0.0, 0.5 },
         Case{ parallax::StereoMode::SideBySide, parallax::Eye::Right, 0.5, 1.0 },
         Case{ parallax::StereoMode::AnaglyphRedCyan, parallax::Eye::Centre, 0.0, 1.0 } })
  {
    pass->SetStereoMode(c.Mode);
    const parallax::Vec3 eye = head.eye(c.Eye, ipd);
    const auto p = parallax::OffAxisProjection::kooima(screen, eye, 0.05, 100.0);
    const parallax::Vec3 ndc = p.ndc(toRoom.applyPoint(centre));
    const double u = c.U0 + (c.U1 - c.U0) * (ndc[0] + 1) / 2, v = (ndc[1] + 1) / 2;
    double origin[3], direction[3];
    ASSERT_TRUE(pass->GetPickRay(u, v, origin, direction));
    // The ray starts at the eye (in world coordinates) and passes through the ball's centre.
    const parallax::Vec3 eyeWorld = toRoom.inverse().applyPoint(eye);
    parallax::Vec3 toCentre;
    double along = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(origin[k], eyeWorld[k], 1e-9);
      toCentre[k] = centre[k] - origin[k];
      along += toCentre[k] * direction[k];
    }
    double miss = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      const double off = toCentre[k] - along * direction[k];
      miss += off * off;
    }
    EXPECT_LT(std::sqrt(miss), 1e-9) << parallax::stereoModeName(c.Mode);
    const auto hit = picker.pick(
      renderer, { origin[0], origin[1], origin[2] }, { direction[0], direction[1], direction[2] });
    ASSERT_EQ(hit.Prop, actor.Get());
    // The near side of the ball: one radius before the centre (tessellation: within 0.3 %).
    EXPECT_NEAR(hit.Distance, along - 0.5, 0.5 * 3e-3);
    EXPECT_GE(hit.CellId, 0);
  }
  // A ray past the ball picks nothing; the eye behind the screen gives no ray.
  pass->SetStereoMode(parallax::StereoMode::Mono);
  double origin[3], direction[3];
  ASSERT_TRUE(pass->GetPickRay(0.02, 0.98, origin, direction));
  EXPECT_EQ(
    picker
      .pick(
        renderer, { origin[0], origin[1], origin[2] }, { direction[0], direction[1], direction[2] })
      .Prop,
    nullptr);
  head.Position = { 0.0, 0.0, -0.3 };
  pass->SetHeadPose(head);
  EXPECT_FALSE(pass->GetPickRay(0.5, 0.5, origin, direction));
}
