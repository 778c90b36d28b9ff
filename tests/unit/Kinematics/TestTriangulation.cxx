// SPDX-License-Identifier: GPL-3.0-or-later
// Cameras, DLT triangulation on a synthetic rig with known points, agreement with OpenCV,
// bright-blob detection on rendered marker images, chessboard calibration on OpenCV's
// stereo sample.
#include "pxBlobDetection.h"
#include "pxCamera.h"
#include "pxCameraCalibration.h"
#include "pxError.h"
#include "pxSyntheticRig.h"
#include "pxTriangulation.h"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

using namespace parallax;

namespace
{
double distance(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return std::sqrt(
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

std::vector<std::array<double, 3>> capturePoints(int n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> xy(-800.0, 800.0);
  std::uniform_real_distribution<double> z(100.0, 1900.0);
  std::vector<std::array<double, 3>> pts;
  for (int i = 0; i < n; ++i)
  {
    pts.push_back({ xy(rng), xy(rng), z(rng) });
  }
  return pts;
}

std::string outputPath(const std::string& name)
{
  std::filesystem::create_directories(PARALLAX_TEST_OUTPUT_DIR);
  return std::string(PARALLAX_TEST_OUTPUT_DIR) + "/" + name;
}

const std::string CalibrationDir = std::string(PARALLAX_SHARED_DATA_DIR) + "/datasets/calibration";
} // namespace

TEST(Camera, ProjectionMatchesOpenCv)
{
  const auto cams = makeRingRig();
  const auto pts = capturePoints(200, 3);
  for (const Camera& cam : cams)
  {
    std::vector<cv::Point3d> object;
    for (const auto& p : pts)
    {
      object.emplace_back(p[0], p[1], p[2]);
    }
    cv::Mat r(3, 3, CV_64F, const_cast<double*>(cam.R.data()));
    cv::Mat rvec;
    cv::Rodrigues(r, rvec);
    cv::Mat t(3, 1, CV_64F, const_cast<double*>(cam.t.data()));
    cv::Mat k(3, 3, CV_64F, const_cast<double*>(cam.K.data()));
    cv::Mat d(1, 5, CV_64F, const_cast<double*>(cam.Distortion.data()));
    std::vector<cv::Point2d> image;
    cv::projectPoints(object, rvec, t, k, d, image);
    for (std::size_t i = 0; i < pts.size(); ++i)
    {
      const auto uv = cam.project(pts[i]);
      ASSERT_NEAR(uv[0], image[i].x, 1e-8);
      ASSERT_NEAR(uv[1], image[i].y, 1e-8);
      // undistort inverts the lens model.
      const auto ab = cam.undistort(uv[0], uv[1]);
      const auto c = cam.toCamera(pts[i]);
      ASSERT_NEAR(ab[0], c[0] / c[2], 1e-12);
      ASSERT_NEAR(ab[1], c[1] / c[2], 1e-12);
    }
  }
}

TEST(Camera, FileRoundTripAndErrors)
{
  const auto cams = makeRingRig();
  for (const char* ext : { ".yml", ".json", ".xml" })
  {
    const std::string path = outputPath(std::string("kinematics-cameras") + ext);
    writeCameras(path, cams);
    const auto back = readCameras(path);
    ASSERT_EQ(back.size(), cams.size());
    for (std::size_t i = 0; i < cams.size(); ++i)
    {
      EXPECT_EQ(back[i].Name, cams[i].Name);
      EXPECT_EQ(back[i].Width, cams[i].Width);
      for (int k = 0; k < 9; ++k)
      {
        EXPECT_DOUBLE_EQ(back[i].K[k], cams[i].K[k]);
        EXPECT_DOUBLE_EQ(back[i].R[k], cams[i].R[k]);
      }
      EXPECT_EQ(back[i].Distortion, cams[i].Distortion);
      EXPECT_DOUBLE_EQ(back[i].t[2], cams[i].t[2]);
    }
  }
  EXPECT_THROW(readCameras("/no/such/cams.yml"), Error);
  const std::string bad = outputPath("kinematics-bad-cameras.yml");
  std::ofstream(bad)
    << "%YAML:1.0\ncameras:\n  - name: a\n    camera_matrix: !!opencv-matrix\n"
       "      rows: 3\n      cols: 3\n      dt: d\n      data: [1, 0, 0, 0, 1, 0, 0, 0, 1]\n";
  try
  {
    readCameras(bad);
    FAIL() << "expected an error";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("rotation"), std::string::npos) << e.what();
  }
  const std::string garbage = outputPath("kinematics-garbage-cameras.yml");
  std::ofstream(garbage) << "this: [is, not\n";
  EXPECT_THROW(readCameras(garbage), Error);
}

TEST(Triangulation, ExactWithoutNoise)
{
  const auto cams = makeRingRig();
  double worst = 0.0;
  for (const auto& X : capturePoints(500, 4))
  {
    const auto obs = observePoint(cams, X);
    ASSERT_GE(obs.size(), 2u);
    const TriangulatedPoint p = triangulateDlt(cams, obs);
    ASSERT_TRUE(p.Valid);
    worst = std::max(worst, distance(p.X, X));
    EXPECT_LT(p.ReprojectionRms, 1e-6);
  }
  EXPECT_LT(worst, 1e-6); // mm, at 3 m from the cameras
}

TEST(Triangulation, BoundedWithNoise)
{
  // 0.5 px of noise, f = 1400 px, about 3.4 m from four cameras: the expected error is about
  // 0.5 / 1400 * 3400 / sqrt(2 * 4 / 3) ~ 0.75 mm per axis.
  const auto cams = makeRingRig();
  double sum = 0.0;
  double worst = 0.0;
  double reprojection = 0.0;
  int n = 0;
  unsigned seed = 10;
  for (const auto& X : capturePoints(1000, 5))
  {
    const auto obs = observePoint(cams, X, 0.5, ++seed);
    const TriangulatedPoint p = triangulateDlt(cams, obs);
    ASSERT_TRUE(p.Valid);
    const double e = distance(p.X, X);
    sum += e * e;
    worst = std::max(worst, e);
    reprojection += p.ReprojectionRms * p.ReprojectionRms;
    ++n;
  }
  EXPECT_LT(std::sqrt(sum / n), 2.0);
  EXPECT_LT(worst, 8.0);
  // Residual per view: sigma^2 (2 * 4 - 3) / 4 per coordinate pair ~ (0.5^2 * 5 / 4).
  EXPECT_NEAR(std::sqrt(reprojection / n), std::sqrt(0.25 * 2 * 5.0 / 8.0), 0.1);
}

TEST(Triangulation, AgreesWithOpenCv)
{
  const auto cams = makeRingRig();
  unsigned seed = 100;
  for (const auto& X : capturePoints(300, 6))
  {
    for (double sigma : { 0.0, 0.3 })
    {
      auto obs = observePoint(cams, X, sigma, ++seed);
      ASSERT_GE(obs.size(), 2u);
      obs.resize(2);
      const TriangulatedPoint ours = triangulateDlt(cams, obs);
      const TriangulatedPoint theirs = triangulateOpenCv(cams, obs[0], obs[1]);
      ASSERT_TRUE(ours.Valid && theirs.Valid);
      // Both minimise an algebraic error (differently scaled), so they agree exactly without
      // noise and to a small fraction of the noise-induced error with it.
      EXPECT_LT(distance(ours.X, theirs.X), sigma == 0.0 ? 1e-5 : 0.5);
      if (sigma == 0.0)
      {
        EXPECT_LT(distance(ours.X, X), 1e-5);
      }
    }
  }
}

TEST(Triangulation, TooFewViewsAndBadIndices)
{
  const auto cams = makeRingRig();
  const auto obs = observePoint(cams, { 0, 0, 1000 });
  EXPECT_FALSE(triangulateDlt(cams, { obs[0] }).Valid);
  EXPECT_THROW(triangulateDlt(cams, { obs[0], { 17, 1.0, 2.0 } }), Error);
  // A point behind the cameras is reported invalid, not silently accepted.
  Camera a;
  a.K = { 1000, 0, 500, 0, 1000, 500, 0, 0, 1 };
  Camera b = a;
  b.t = { -100, 0, 0 };
  const std::vector<Camera> pair{ a, b };
  // Rays that meet behind both cameras.
  const TriangulatedPoint p =
    triangulateDlt(pair, { { 0, 500.0 - 100.0, 500.0 }, { 1, 500.0, 500.0 } });
  EXPECT_FALSE(p.Valid);
}

TEST(Triangulation, ObservationFile)
{
  const auto cams = makeRingRig();
  const std::string path = outputPath("kinematics-observations.csv");
  {
    std::ofstream out(path);
    out << "frame,point,camera,u,v\n1,M1,cam0,100.5,200\n1,M1,1,110,210\n2,M1,cam2,1,2\n";
  }
  const auto groups = readObservations(path, cams);
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].Views.size(), 2u);
  EXPECT_EQ(groups[0].Views[1].Camera, 1u);
  EXPECT_EQ(groups[1].Frame, 2);
  const char* bad[] = { "frame,point,cam\n",
    "frame,point,camera,u,v\n1,M,cam9,1,2\n",
    "frame,point,camera,u,v\n1,M,cam0,x,2\n",
    "frame,point,camera,u,v\n1,M,cam0,1,2\n1,M,0,3,4\n",
    "frame,point,camera,u,v\n1,M,cam0,1\n" };
  for (const char* text : bad)
  {
    std::ofstream(path) << text;
    try
    {
      readObservations(path, cams);
      FAIL() << "expected an error for " << text;
    }
    catch (const Error& e)
    {
      EXPECT_EQ(e.subject(), path);
    }
  }
}

TEST(BlobDetection, SubPixelCentroidsOnRenderedMarkers)
{
  const auto cams = makeRingRig();
  const auto pts = capturePoints(40, 8);
  for (const Camera& cam : cams)
  {
    const GrayImage image = renderMarkers(cam, pts, 1.6);
    for (double threshold : { 60.0, -1.0 })
    {
      BlobOptions options;
      options.Threshold = threshold;
      const auto blobs = detectBlobs(image, options);
      int matched = 0;
      double worst = 0.0;
      for (const auto& X : pts)
      {
        const auto uv = cam.project(X);
        double best = 1e9;
        for (const Blob& b : blobs)
        {
          best = std::min(best, std::hypot(b.x - uv[0], b.y - uv[1]));
        }
        if (best < 1.0)
        {
          ++matched;
          worst = std::max(worst, best);
        }
      }
      // Overlapping spots merge into one blob; nearly all markers are separate here.
      EXPECT_GE(matched, 36);
      EXPECT_LT(worst, 0.05) << "threshold " << threshold;
    }
  }
}

TEST(BlobDetection, ReadsImagesAndRejectsBadOnes)
{
  const std::string path = CalibrationDir + "/left01.jpg";
  if (!std::filesystem::exists(path))
  {
    GTEST_SKIP() << "shared data not found: " << path;
  }
  const GrayImage image = readGrayImage(path);
  EXPECT_EQ(image.Width, 640);
  EXPECT_EQ(image.Height, 480);
  EXPECT_THROW(readGrayImage("/no/such/image.png"), Error);
  const std::string bad = outputPath("kinematics-not-an-image.png");
  std::ofstream(bad) << "not a png";
  EXPECT_THROW(readGrayImage(bad), Error);
}

TEST(CameraCalibration, OpenCvStereoSample)
{
  std::vector<std::string> left;
  std::vector<std::string> right;
  for (int i : { 1, 2, 3, 4, 5, 6, 7, 8, 9, 11, 12, 13, 14 })
  {
    char name[32];
    std::snprintf(name, sizeof(name), "%02d.jpg", i);
    left.push_back(CalibrationDir + "/left" + name);
    right.push_back(CalibrationDir + "/right" + name);
  }
  if (!std::filesystem::exists(left.front()))
  {
    GTEST_SKIP() << "shared data not found: " << CalibrationDir;
  }
  // PROVENANCE: OpenCV finds the 9x6 inner corners in all 26 images.
  const CalibrationResult mono = calibrateChessboard(left);
  EXPECT_EQ(mono.Used.size(), 13u);
  EXPECT_TRUE(mono.Rejected.empty());
  EXPECT_LT(mono.Rms, 0.5);
  // A 640x480 camera: principal point near the centre, square pixels.
  EXPECT_NEAR(mono.Camera.K[2], 320.0, 40.0);
  EXPECT_NEAR(mono.Camera.K[5], 240.0, 40.0);
  EXPECT_NEAR(mono.Camera.K[0] / mono.Camera.K[4], 1.0, 0.01);

  const StereoCalibrationResult stereo = calibrateStereo(left, right);
  ASSERT_EQ(stereo.Cameras.size(), 2u);
  EXPECT_EQ(stereo.UsedPairs.size(), 13u);
  EXPECT_LT(stereo.Rms, 1.0);
  // Independent check on real data: triangulate the corners of one pair with the calibrated
  // rig; neighbouring corners must be one square (the unit) apart.
  const ChessboardView a = findChessboard(left[0]);
  const ChessboardView b = findChessboard(right[0]);
  ASSERT_TRUE(a.Found && b.Found);
  std::vector<std::array<double, 3>> corners;
  for (std::size_t i = 0; i < a.Corners.size(); ++i)
  {
    const TriangulatedPoint p = triangulateDlt(stereo.Cameras,
      { { 0, a.Corners[i][0], a.Corners[i][1] }, { 1, b.Corners[i][0], b.Corners[i][1] } });
    ASSERT_TRUE(p.Valid);
    EXPECT_LT(p.ReprojectionRms, 2.0);
    corners.push_back(p.X);
  }
  double sum = 0.0;
  int n = 0;
  for (int r = 0; r < 6; ++r)
  {
    for (int c = 0; c + 1 < 9; ++c)
    {
      const double d = distance(corners[r * 9 + c], corners[r * 9 + c + 1]);
      // Short baseline (about 3.3 squares) against a board some 10 squares away: single
      // distances scatter by a few per cent in depth; their mean is tight.
      EXPECT_NEAR(d, 1.0, 0.15);
      sum += d;
      ++n;
    }
  }
  EXPECT_NEAR(sum / n, 1.0, 0.01);
}
