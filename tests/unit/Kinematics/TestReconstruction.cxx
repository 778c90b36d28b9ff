// SPDX-License-Identifier: GPL-3.0-or-later
// Multi-camera optical reconstruction: DLT calibration of a rig of 3 to 6 cameras from a 3-D
// calibration object (known answers; OpenCV's calibrateCamera as the peer), epipolar matching
// of unlabelled blobs, and the whole chain on rendered marker images.
#include "pxBlobDetection.h"
#include "pxCamera.h"
#include "pxDltCalibration.h"
#include "pxError.h"
#include "pxMarkerMatching.h"
#include "pxSyntheticRig.h"
#include "pxTriangulation.h"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <cmath>
#include <random>

using namespace parallax;

namespace
{
double distance(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return std::sqrt(
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

/** A 3-D calibration frame: a 4 x 4 x 3 lattice of points, 400 mm apart, around (0, 0, 1000). */
std::vector<std::array<double, 3>> calibrationObject()
{
  std::vector<std::array<double, 3>> pts;
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      for (int k = 0; k < 3; ++k)
      {
        pts.push_back({ -600.0 + 400.0 * i, -600.0 + 400.0 * j, 600.0 + 400.0 * k });
      }
    }
  }
  return pts;
}

CalibrationView viewOf(const Camera& cam,
  const std::vector<std::array<double, 3>>& object,
  double noise,
  unsigned seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, noise > 0.0 ? noise : 1.0);
  CalibrationView v;
  v.Camera = cam.Name;
  v.Width = cam.Width;
  v.Height = cam.Height;
  for (const auto& X : object)
  {
    auto uv = cam.project(X);
    if (noise > 0.0)
    {
      uv[0] += n(rng);
      uv[1] += n(rng);
    }
    v.World.push_back(X);
    v.Pixels.push_back(uv);
  }
  return v;
}

std::vector<std::array<double, 3>> capturePoints(int n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> xy(-700.0, 700.0);
  std::uniform_real_distribution<double> z(200.0, 1800.0);
  std::vector<std::array<double, 3>> pts;
  for (int i = 0; i < n; ++i)
  {
    pts.push_back({ xy(rng), xy(rng), z(rng) });
  }
  return pts;
}

/** The reconstructed point nearest to X and its distance. */
double nearest(const std::vector<ReconstructedMarker>& found, const std::array<double, 3>& X)
{
  double best = std::numeric_limits<double>::infinity();
  for (const auto& r : found)
  {
    best = std::min(best, distance(r.Point.X, X));
  }
  return best;
}
} // namespace

// Without noise and distortion the DLT gives the rig back: K, R, t of every camera.
TEST(DltCalibration, RecoversKnownCamerasOfARing)
{
  for (int count : { 3, 4, 6 })
  {
    RingRigOptions options;
    options.Cameras = count;
    options.Distortion.clear();
    const std::vector<Camera> truth = makeRingRig(options);
    std::vector<CalibrationView> views;
    for (const Camera& cam : truth)
    {
      views.push_back(viewOf(cam, calibrationObject(), 0.0, 1));
    }
    const std::vector<DltCalibrationResult> rig = calibrateRig(views);
    ASSERT_EQ(rig.size(), truth.size());
    for (std::size_t c = 0; c < truth.size(); ++c)
    {
      SCOPED_TRACE(truth[c].Name);
      const Camera& cam = rig[c].Camera;
      EXPECT_EQ(cam.Name, truth[c].Name);
      for (std::size_t i = 0; i < 9; ++i)
      {
        EXPECT_NEAR(cam.K[i], truth[c].K[i], 1e-6 * 1400.0) << "K " << i;
        EXPECT_NEAR(cam.R[i], truth[c].R[i], 1e-8) << "R " << i;
      }
      for (std::size_t i = 0; i < 3; ++i)
      {
        EXPECT_NEAR(cam.t[i], truth[c].t[i], 1e-5) << "t " << i;
      }
      EXPECT_LT(rig[c].Rms, 1e-6);
    }
  }
}

// With 0.3 px noise: the intrinsics within 1 %, the centres within 10 mm of the truth, and
// OpenCV's calibrateCamera (started from our K, CALIB_USE_INTRINSIC_GUESS, no distortion)
// lands at the same calibration; its reprojection error is not better than ours by more than
// a few percent (both are least-squares fits of the same data, ours algebraic).
TEST(DltCalibration, NoisyCalibrationAgreesWithOpenCv)
{
  RingRigOptions options;
  options.Cameras = 4;
  options.Distortion.clear();
  const std::vector<Camera> truth = makeRingRig(options);
  for (std::size_t c = 0; c < truth.size(); ++c)
  {
    SCOPED_TRACE(truth[c].Name);
    const CalibrationView view =
      viewOf(truth[c], calibrationObject(), 0.3, 10 + static_cast<unsigned>(c));
    const DltCalibrationResult ours = calibrateDlt(view);
    const DltCalibrationResult cv = refineCalibration(view, ours.Camera, false);
    EXPECT_TRUE(cv.Refined);
    for (std::size_t i : { 0u, 2u, 4u, 5u })
    {
      EXPECT_NEAR(ours.Camera.K[i], truth[c].K[i], 0.01 * truth[c].K[0]) << "K " << i;
      EXPECT_NEAR(ours.Camera.K[i], cv.Camera.K[i], 0.005 * truth[c].K[0]) << "K " << i;
    }
    EXPECT_LT(distance(ours.Camera.centre(), truth[c].centre()), 10.0);
    EXPECT_LT(distance(ours.Camera.centre(), cv.Camera.centre()), 5.0);
    EXPECT_LT(ours.Rms, 0.5);
    EXPECT_GT(ours.Rms, 0.1);
    EXPECT_LT(ours.Rms, cv.Rms * 1.05);
    // OpenCV's own reprojection of its result equals ours of its result.
    std::vector<cv::Point3d> object;
    for (const auto& X : view.World)
    {
      object.emplace_back(X[0], X[1], X[2]);
    }
    cv::Mat r(3, 3, CV_64F, const_cast<double*>(cv.Camera.R.data()));
    cv::Mat rvec;
    cv::Rodrigues(r, rvec);
    cv::Mat t(3, 1, CV_64F, const_cast<double*>(cv.Camera.t.data()));
    cv::Mat k(3, 3, CV_64F, const_cast<double*>(cv.Camera.K.data()));
    std::vector<cv::Point2d> image;
    cv::projectPoints(object, rvec, t, k, cv::noArray(), image);
    const auto mine = cv.Camera.project(view.World[5]);
    EXPECT_NEAR(mine[0], image[5].x, 1e-6);
    EXPECT_NEAR(mine[1], image[5].y, 1e-6);
  }
}

// Lens distortion: the linear DLT leaves pixels of error; the OpenCV refinement finds the
// coefficients and the residual drops to the noise level.
TEST(DltCalibration, RefinementAddsDistortion)
{
  const std::vector<Camera> truth = makeRingRig(); // k1 = -0.12, k2 = 0.05, tangential terms
  const CalibrationView view = viewOf(truth[0], calibrationObject(), 0.0, 1);
  const DltCalibrationResult dlt = calibrateDlt(view);
  EXPECT_GT(dlt.Rms, 0.5);
  const DltCalibrationResult refined = refineCalibration(view, dlt.Camera, true);
  EXPECT_LT(refined.Rms, 1e-3);
  ASSERT_EQ(refined.Camera.Distortion.size(), 5u);
  EXPECT_NEAR(refined.Camera.Distortion[0], -0.12, 0.01);
  EXPECT_NEAR(refined.Camera.K[0], truth[0].K[0], 1.0);
  EXPECT_LT(distance(refined.Camera.centre(), truth[0].centre()), 1.0);
}

TEST(DltCalibration, BadInputIsAnErrorNamingTheCamera)
{
  const std::vector<Camera> truth = makeRingRig();
  CalibrationView few = viewOf(truth[1], calibrationObject(), 0.0, 1);
  few.World.resize(5);
  few.Pixels.resize(5);
  try
  {
    calibrateDlt(few);
    FAIL() << "no error";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("cam1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("at least 6"), std::string::npos) << e.what();
  }
  // A planar object: the DLT is not determined.
  std::vector<std::array<double, 3>> plane;
  for (const auto& X : calibrationObject())
  {
    if (X[2] == 600.0)
    {
      plane.push_back(X);
    }
  }
  try
  {
    calibrateDlt(viewOf(truth[1], plane, 0.0, 1));
    FAIL() << "no error for a planar object";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("coplanar"), std::string::npos) << e.what();
  }
}

// Unlabelled blobs, shuffled per camera, some markers hidden from one camera: every marker
// is found once, at its true position (noise-free) or within the noise (0.3 px), no ghosts.
TEST(MarkerMatching, FindsEveryMarkerFromUnlabelledBlobs)
{
  for (int count : { 3, 4, 6 })
  {
    for (double noise : { 0.0, 0.3 })
    {
      SCOPED_TRACE(std::to_string(count) + " cameras, noise " + std::to_string(noise));
      RingRigOptions options;
      options.Cameras = count;
      const std::vector<Camera> cams = makeRingRig(options);
      const auto truth = capturePoints(30, 7);
      std::vector<std::vector<std::array<double, 2>>> blobs(cams.size());
      std::mt19937 rng(5);
      std::normal_distribution<double> n(0.0, 1.0);
      for (std::size_t p = 0; p < truth.size(); ++p)
      {
        for (std::size_t c = 0; c < cams.size(); ++c)
        {
          if (count > 3 && (p + c) % 5 == 0)
          {
            continue; // occluded in this camera
          }
          auto uv = cams[c].project(truth[p]);
          blobs[c].push_back({ uv[0] + noise * n(rng), uv[1] + noise * n(rng) });
        }
      }
      for (auto& b : blobs)
      {
        std::shuffle(b.begin(), b.end(), rng);
      }
      MatchingOptions mo;
      mo.Tolerance = noise > 0.0 ? 2.0 : 0.5;
      const std::vector<ReconstructedMarker> found = reconstructMarkers(cams, blobs, mo);
      EXPECT_EQ(found.size(), truth.size());
      double worst = 0.0;
      for (const auto& X : truth)
      {
        worst = std::max(worst, nearest(found, X));
      }
      EXPECT_LT(worst, noise > 0.0 ? 3.0 : 1e-6);
      for (const auto& r : found)
      {
        EXPECT_GE(r.Point.Views, 3);
        ASSERT_EQ(r.Blobs.size(), cams.size());
      }
    }
  }
}

// The epipolar distance is zero for true correspondences and grows with the offset.
TEST(MarkerMatching, EpipolarDistanceOfTrueAndFalsePairs)
{
  const std::vector<Camera> cams = makeRingRig();
  const auto pts = capturePoints(20, 2);
  for (const auto& X : pts)
  {
    const auto u0 = cams[0].project(X);
    const auto u1 = cams[1].project(X);
    EXPECT_LT(epipolarDistance(cams[0], u0, cams[1], u1), 1e-6);
  }
  const auto u0 = cams[0].project(pts[0]);
  const auto u1 = cams[1].project(pts[1]);
  EXPECT_GT(epipolarDistance(cams[0], u0, cams[1], u1), 1.0);
  EXPECT_THROW(reconstructMarkers(cams, { {}, {} }), Error);
}

// The whole chain on rendered images: calibrate the rig by the DLT from a rendered
// calibration object (blobs matched to the known points by their projection through the
// true cameras, as a user's wand labelling would), then detect blobs in images of 20
// markers, match them by the epipolar constraint and triangulate: within 1 mm.
TEST(MarkerMatching, RenderedImagesToPositions)
{
  RingRigOptions options;
  options.Cameras = 4;
  options.Distortion.clear();
  const std::vector<Camera> truth = makeRingRig(options);
  std::vector<CalibrationView> views;
  for (const Camera& cam : truth)
  {
    const auto object = calibrationObject();
    const GrayImage image = renderMarkers(cam, object, 1.6);
    const std::vector<Blob> found = detectBlobs(image);
    CalibrationView v;
    v.Camera = cam.Name;
    v.Width = cam.Width;
    v.Height = cam.Height;
    for (const auto& X : object)
    {
      const auto uv = cam.project(X);
      const Blob* best = nullptr;
      for (const Blob& b : found)
      {
        if (std::hypot(b.x - uv[0], b.y - uv[1]) < 2.0)
        {
          best = &b;
        }
      }
      if (best)
      {
        v.World.push_back(X);
        v.Pixels.push_back({ best->x, best->y });
      }
    }
    ASSERT_GE(v.World.size(), 40u) << cam.Name << ": calibration blobs not found (merged?)";
    views.push_back(std::move(v));
  }
  std::vector<Camera> rig;
  for (const auto& r : calibrateRig(views))
  {
    EXPECT_LT(r.Rms, 0.1) << r.Camera.Name;
    rig.push_back(r.Camera);
  }
  const auto markers = capturePoints(20, 11);
  std::vector<std::vector<std::array<double, 2>>> blobs;
  for (const Camera& cam : truth)
  {
    std::vector<std::array<double, 2>> centres;
    for (const Blob& b : detectBlobs(renderMarkers(cam, markers, 1.6)))
    {
      centres.push_back({ b.x, b.y });
    }
    blobs.push_back(std::move(centres));
  }
  const auto found = reconstructMarkers(rig, blobs);
  EXPECT_GE(found.size(), 18u); // two markers may merge in one image
  EXPECT_LE(found.size(), 20u);
  std::size_t close = 0;
  for (const auto& X : markers)
  {
    close += nearest(found, X) < 1.0 ? 1 : 0;
  }
  EXPECT_GE(close, 18u);
  for (const auto& r : found)
  {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& X : markers)
    {
      best = std::min(best, distance(r.Point.X, X));
    }
    EXPECT_LT(best, 1.0) << "ghost point at " << r.Point.X[0] << ", " << r.Point.X[1];
  }
}
