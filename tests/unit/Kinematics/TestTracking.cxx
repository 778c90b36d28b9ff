// SPDX-License-Identifier: GPL-3.0-or-later
// Reconstruction over a sequence of frames: per-frame epipolar matching and DLT, then marker
// tracking with a constant-velocity prediction and labelling from reference markers, on a
// synthetic rig whose answer is known; ghost points of two-camera matching.
#include "pxCamera.h"
#include "pxError.h"
#include "pxMarkerMatching.h"
#include "pxMarkerTracker.h"
#include "pxSyntheticRig.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

using namespace parallax;

namespace
{
using Vec3 = std::array<double, 3>;

double distance(const Vec3& a, const Vec3& b)
{
  return std::sqrt(
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

/** Six markers on circles (radius 200 mm, 0.05 rad per frame: 10 mm/frame), known at frame f. */
Vec3 truth(std::size_t marker, std::size_t frame)
{
  const double phase = 1.047 * static_cast<double>(marker);
  const double a = phase + 0.05 * static_cast<double>(frame);
  const double radius = 200.0 + 40.0 * static_cast<double>(marker % 3);
  return {
    radius * std::cos(a), radius * std::sin(a), 700.0 + 120.0 * static_cast<double>(marker)
  };
}

bool hidden(std::size_t marker, std::size_t frame)
{
  return marker == 2 && frame >= 15 && frame <= 17; // occluded from every camera
}

/** Per frame, per camera: the shuffled blobs of the visible markers (noise in pixels). */
std::vector<std::vector<std::vector<std::array<double, 2>>>> blobSequence(
  const std::vector<Camera>& cams,
  std::size_t frames,
  double noise)
{
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<std::vector<std::vector<std::array<double, 2>>>> out(frames);
  for (std::size_t f = 0; f < frames; ++f)
  {
    out[f].resize(cams.size());
    for (std::size_t m = 0; m < 6; ++m)
    {
      if (hidden(m, f))
      {
        continue;
      }
      for (std::size_t c = 0; c < cams.size(); ++c)
      {
        const auto uv = cams[c].project(truth(m, f));
        out[f][c].push_back({ uv[0] + noise * n(rng), uv[1] + noise * n(rng) });
      }
    }
    for (auto& b : out[f])
    {
      std::shuffle(b.begin(), b.end(), rng);
    }
  }
  return out;
}
} // namespace

// 4 cameras, 40 frames, one marker hidden for 3 frames: 6 tracks, labelled from the frame-0
// positions, every sample at its true position (noise-free: 1e-6 mm; 0.3 px: a few mm), the
// gap invalid and the track continued after it.
TEST(MarkerTracking, ReconstructsAndLabelsASequence)
{
  RingRigOptions options;
  options.Cameras = 4;
  const std::vector<Camera> cams = makeRingRig(options);
  const std::size_t frames = 40;
  std::vector<ReferenceMarker> reference;
  const char* names[6] = { "LASI", "RASI", "LPSI", "RPSI", "LKNE", "RKNE" };
  for (std::size_t m = 0; m < 6; ++m)
  {
    reference.push_back({ names[m], truth(m, 0) });
  }
  std::reverse(reference.begin(), reference.end()); // the trial follows the reference's order
  for (double noise : { 0.0, 0.3 })
  {
    SCOPED_TRACE("noise " + std::to_string(noise));
    const auto blobs = blobSequence(cams, frames, noise);
    MatchingOptions mo;
    mo.Tolerance = noise > 0.0 ? 2.0 : 0.5;
    std::vector<std::vector<Vec3>> points(frames);
    for (std::size_t f = 0; f < frames; ++f)
    {
      for (const ReconstructedMarker& r : reconstructMarkers(cams, blobs[f], mo))
      {
        points[f].push_back(r.Point.X);
        EXPECT_FALSE(r.PossibleGhost);
      }
      EXPECT_EQ(points[f].size(), f >= 15 && f <= 17 ? 5u : 6u) << "frame " << f;
    }
    TrackingOptions to;
    to.MaxDistance = 15.0;
    to.Rate = 120.0;
    const TrackingResult result = trackMarkers(points, to, reference);
    ASSERT_EQ(result.Trial.markerCount(), 6u);
    EXPECT_EQ(result.LabelledTracks, 6u);
    EXPECT_EQ(result.DroppedTracks, 0u);
    EXPECT_EQ(result.Trial.Frames, frames);
    EXPECT_DOUBLE_EQ(result.Trial.Rate, 120.0);
    double worst = 0.0;
    for (std::size_t i = 0; i < 6; ++i)
    {
      const std::size_t m = 5 - i; // reversed reference
      EXPECT_EQ(result.Trial.Labels[i], names[m]);
      for (std::size_t f = 0; f < frames; ++f)
      {
        ASSERT_EQ(result.Trial.valid(f, i), !hidden(m, f)) << names[m] << " frame " << f;
        if (!hidden(m, f))
        {
          const float* p = result.Trial.position(f, i);
          worst = std::max(worst, distance({ p[0], p[1], p[2] }, truth(m, f)));
        }
      }
    }
    EXPECT_LT(worst, noise > 0.0 ? 3.0 : 1e-3);
    EXPECT_EQ(result.Lengths[3], frames - 3); // LPSI: 3 frames hidden
  }
}

// Two markers passing each other at 20 mm/frame, 5 mm apart: the plain nearest neighbour swaps
// them where they pass, the constant-velocity prediction keeps each on its own line.
TEST(MarkerTracking, PredictionKeepsPassingMarkersApart)
{
  std::vector<std::vector<Vec3>> points;
  for (int f = 0; f < 20; ++f)
  {
    const Vec3 a{ 20.0 * f, 0.0, 0.0 };
    const Vec3 b{ 190.0 - 20.0 * f, 5.0, 0.0 };
    points.push_back(f % 2 ? std::vector<Vec3>{ a, b } : std::vector<Vec3>{ b, a });
  }
  TrackingOptions to;
  to.MaxDistance = 30.0;
  for (bool predict : { true, false })
  {
    to.Predict = predict;
    const TrackingResult r = trackMarkers(points, to);
    ASSERT_EQ(r.Trial.markerCount(), 2u);
    // Track T1 started at a = (0, 0, 0) (frame 0 lists b first: T1 is b; find the one at a).
    const std::size_t ta = r.Trial.position(0, 0)[0] == 0.0f ? 0 : 1;
    const float* end = r.Trial.position(19, ta);
    if (predict)
    {
      EXPECT_FLOAT_EQ(end[0], 380.0f);
      EXPECT_FLOAT_EQ(end[1], 0.0f);
      for (int f = 0; f < 20; ++f)
      {
        EXPECT_FLOAT_EQ(r.Trial.position(static_cast<std::size_t>(f), ta)[1], 0.0f) << f;
      }
    }
    else
    {
      EXPECT_FLOAT_EQ(end[1], 5.0f) << "the nearest neighbour was expected to swap";
    }
  }
  // A one-frame point far from everything is a dropped (ghost-like) track.
  points[7].push_back({ 1000.0, 1000.0, 1000.0 });
  to.Predict = true;
  const TrackingResult r = trackMarkers(points, to);
  EXPECT_EQ(r.Trial.markerCount(), 2u);
  EXPECT_EQ(r.DroppedTracks, 1u);
  EXPECT_EQ(r.DroppedPoints, 1u);
  EXPECT_EQ(r.Assignment[7].back(), -1);
  EXPECT_THROW(trackMarkers(points, TrackingOptions{ 0.0 }), Error);
}

// Two markers on one epipolar plane of a two-camera rig: their blobs pair up both ways, so two
// views cannot tell the true points from the ghosts and every accepted point is flagged; a third
// camera off the plane resolves them (3 views, no flag, the true positions).
TEST(MarkerTracking, GhostPointsOfTwoViewMatchingAreFlagged)
{
  RingRigOptions options;
  options.Cameras = 4;
  options.Distortion.clear();
  const std::vector<Camera> ring = makeRingRig(options);
  const std::vector<Camera> two{ ring[0], ring[1] };
  const Vec3 c0 = ring[0].centre();
  const Vec3 c1 = ring[1].centre();
  const Vec3 x1{ 50.0, -80.0, 1000.0 };
  // x2 = x1 + 0.15 (c1 - c0) + 0.1 (x1 - c0): in the plane through c0, c1 and x1.
  Vec3 x2{};
  for (int k = 0; k < 3; ++k)
  {
    const auto i = static_cast<std::size_t>(k);
    x2[i] = x1[i] + 0.15 * (c1[i] - c0[i]) + 0.1 * (x1[i] - c0[i]);
  }
  std::vector<std::vector<std::array<double, 2>>> blobs(2);
  for (std::size_t c = 0; c < 2; ++c)
  {
    for (const Vec3& x : { x1, x2 })
    {
      blobs[c].push_back(two[c].project(x));
    }
  }
  EXPECT_LT(epipolarDistance(two[0], blobs[0][0], two[1], blobs[1][1]), 1e-6);
  MatchingOptions mo;
  mo.Tolerance = 0.5;
  mo.MinViews = 2;
  const auto found = reconstructMarkers(two, blobs, mo);
  ASSERT_FALSE(found.empty());
  for (const auto& r : found)
  {
    EXPECT_TRUE(r.PossibleGhost);
  }
  // A point off that plane pairs one way only: not flagged.
  const Vec3 x3{ -300.0, 250.0, 1400.0 };
  for (std::size_t c = 0; c < 2; ++c)
  {
    blobs[c].push_back(two[c].project(x3));
  }
  bool sawX3 = false;
  for (const auto& r : reconstructMarkers(two, blobs, mo))
  {
    if (distance(r.Point.X, x3) < 1e-6)
    {
      sawX3 = true;
      EXPECT_FALSE(r.PossibleGhost);
    }
  }
  EXPECT_TRUE(sawX3);
  // Three cameras: the third resolves the ambiguity.
  const std::vector<Camera> three{ ring[0], ring[1], ring[2] };
  std::vector<std::vector<std::array<double, 2>>> blobs3(3);
  for (std::size_t c = 0; c < 3; ++c)
  {
    for (const Vec3& x : { x1, x2 })
    {
      blobs3[c].push_back(three[c].project(x));
    }
  }
  mo.MinViews = 0;
  const auto resolved = reconstructMarkers(three, blobs3, mo);
  ASSERT_EQ(resolved.size(), 2u);
  for (const auto& r : resolved)
  {
    EXPECT_FALSE(r.PossibleGhost);
    EXPECT_EQ(r.Point.Views, 3);
    EXPECT_LT(std::min(distance(r.Point.X, x1), distance(r.Point.X, x2)), 1e-6);
  }
}

// The CLI test's input (cli.kinematics.reconstruct_sequence: tests/data/Kinematics/
// sequence.blobs.csv, sequence.reference.csv and ring4.cameras.yml) is this generator's output:
// written again here and compared number by number, so the files and the truth stay in step.
TEST(MarkerTracking, CliTestDataIsTheSyntheticSequence)
{
  RingRigOptions options;
  options.Cameras = 4;
  const std::vector<Camera> cams = makeRingRig(options);
  const std::string dir = std::string(PARALLAX_TEST_OUTPUT_DIR) + "/tracking";
  std::filesystem::create_directories(dir);
  writeCameras(dir + "/ring4.cameras.yml", cams);
  const auto blobs = blobSequence(cams, 40, 0.0);
  std::ofstream out(dir + "/sequence.blobs.csv");
  out.precision(10);
  out << "frame,camera,u,v\n";
  for (std::size_t f = 0; f < blobs.size(); ++f)
  {
    for (std::size_t c = 0; c < cams.size(); ++c)
    {
      for (const auto& b : blobs[f][c])
      {
        out << f + 1 << "," << cams[c].Name << "," << b[0] << "," << b[1] << "\n";
      }
    }
  }
  std::ofstream ref(dir + "/reference.csv");
  ref.precision(10);
  ref << "# parallax-markers units=mm rate=120 first_frame=1\n";
  ref << "frame,time,A_x,A_y,A_z,B_x,B_y,B_z,C_x,C_y,C_z,D_x,D_y,D_z,E_x,E_y,E_z,F_x,F_y,F_z\n1,0";
  for (std::size_t m = 0; m < 6; ++m)
  {
    const Vec3 p = truth(m, 0);
    ref << "," << p[0] << "," << p[1] << "," << p[2];
  }
  ref << "\n";
  // Two markers on one epipolar plane of cam0 and cam1, seen by those two only: the blob list
  // of cli.kinematics.reconstruct_ghosts (--min-views 2 reports possible ghosts).
  std::ofstream ghosts(dir + "/ghosts.blobs.csv");
  ghosts.precision(10);
  ghosts << "frame,camera,u,v\n";
  {
    const Vec3 c0 = cams[0].centre();
    const Vec3 c1 = cams[1].centre();
    const Vec3 x1{ 50.0, -80.0, 1000.0 };
    Vec3 x2{};
    for (std::size_t i = 0; i < 3; ++i)
    {
      x2[i] = x1[i] + 0.15 * (c1[i] - c0[i]) + 0.1 * (x1[i] - c0[i]);
    }
    for (std::size_t c = 0; c < 2; ++c)
    {
      for (const Vec3& x : { x1, x2 })
      {
        const auto uv = cams[c].project(x);
        ghosts << "1," << cams[c].Name << "," << uv[0] << "," << uv[1] << "\n";
      }
    }
  }
  ASSERT_TRUE(out.good() && ref.good() && ghosts.good());
  out.close();
  ref.close();
  ghosts.close();
  const std::string data = std::string(PARALLAX_TEST_DATA_DIR) + "/Kinematics/";
  const std::pair<std::string, std::string> pairs[] = {
    { dir + "/sequence.blobs.csv", data + "sequence.blobs.csv" },
    { dir + "/reference.csv", data + "sequence.reference.csv" },
    { dir + "/ghosts.blobs.csv", data + "ghosts.blobs.csv" },
  };
  for (const auto& [written, committed] : pairs)
  {
    std::ifstream a(written);
    std::ifstream b(committed);
    ASSERT_TRUE(b.good()) << committed;
    std::string la;
    std::string lb;
    std::size_t line = 0;
    while (std::getline(a, la))
    {
      ++line;
      ASSERT_TRUE(static_cast<bool>(std::getline(b, lb))) << committed << " ends at " << line;
      // Cells: equal text, or numbers within 1e-6 (the last printed digit may differ).
      std::istringstream ca(la);
      std::istringstream cb(lb);
      std::string x;
      std::string y;
      while (std::getline(ca, x, ','))
      {
        ASSERT_TRUE(static_cast<bool>(std::getline(cb, y, ','))) << committed << ":" << line;
        if (x != y)
        {
          EXPECT_NEAR(std::stod(x), std::stod(y), 1e-6) << committed << ":" << line;
        }
      }
    }
    EXPECT_FALSE(static_cast<bool>(std::getline(b, lb))) << committed << " has more lines";
  }
  const std::vector<Camera> committedRig = readCameras(data + "ring4.cameras.yml");
  ASSERT_EQ(committedRig.size(), cams.size());
  for (std::size_t c = 0; c < cams.size(); ++c)
  {
    for (std::size_t i = 0; i < 9; ++i)
    {
      EXPECT_NEAR(committedRig[c].K[i], cams[c].K[i], 1e-9);
      EXPECT_NEAR(committedRig[c].R[i], cams[c].R[i], 1e-9);
    }
  }
}
