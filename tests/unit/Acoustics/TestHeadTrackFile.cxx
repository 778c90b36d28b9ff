// SPDX-License-Identifier: GPL-3.0-or-later
// Head trajectories for the listener: the Display dock's CSV and the pose CSV of `parallax
// fit` (a motion-capture head segment, lab z up in mm) into scene keyframes, their use as the
// scene's listener, and clear errors for bad files.
#include "pxAcousticsTestUtilities.h"

#include "pxError.h"
#include "pxHeadTrackFile.h"
#include "pxSoundScene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

using parallax::HeadKeyframe;
using parallax::HeadTrackFile;

namespace
{
constexpr double Pi = 3.14159265358979323846;

std::string error(const std::string& text, const HeadTrackFile::Options& o = {})
{
  try
  {
    HeadTrackFile::parse(text, "head.csv", o);
  }
  catch (const parallax::Error& e)
  {
    return e.what();
  }
  return "no error";
}

// A fit row: rotation about lab z by a degrees, translation p (mm).
std::string fitRow(int frame, double t, const char* segment, double a, double px, double py)
{
  const double c = std::cos(a * Pi / 180), s = std::sin(a * Pi / 180);
  std::ostringstream o;
  o << std::setprecision(17) << frame << "," << t << "," << segment << ",1,0,4," << c << "," << -s
    << ",0," << s << "," << c << ",0,0,0,1," << px << "," << py << ",1500,0.4\n";
  return o.str();
}
const char* fitHeader =
  "frame,time,segment,valid,degenerate,n_markers,r00,r01,r02,r10,r11,r12,r20,r21,r22,px,py,pz,"
  "rms\n";
}

TEST(HeadTrackFile, PoseAnglesRoundTrip)
{
  HeadKeyframe k;
  k.Yaw = 35;
  k.Pitch = -20;
  k.Roll = 10;
  double y, p, r;
  HeadKeyframe::angles(k.pose(), y, p, r);
  EXPECT_NEAR(y, 35, 1e-9);
  EXPECT_NEAR(p, -20, 1e-9);
  EXPECT_NEAR(r, 10, 1e-9);
  // Yaw 90: the head's forward (-z) points to the world's -x.
  const auto f = HeadKeyframe{ 0, { 0, 0, 0 }, 90, 0, 0 }.pose().applyDirection({ 0, 0, -1 });
  EXPECT_NEAR(f[0], -1, 1e-12);
}

TEST(HeadTrackFile, DisplayTrajectory)
{
  const auto k = HeadTrackFile::parse(
    "# recorded\nt,x,y,z,yaw,pitch,roll\n0,0,1.6,0,0,0,0\n\n0.5,0.1,1.6,0,170,5,0\n"
    "1.0,0.2,1.6,0,-170,0,0\n",
    "head.csv",
    {});
  ASSERT_EQ(k.size(), 3u);
  EXPECT_DOUBLE_EQ(k[1].Position[0], 0.1);
  EXPECT_DOUBLE_EQ(k[1].Pitch, 5);
  // -170 after 170 is unwrapped to 190: interpolation goes the short way.
  EXPECT_DOUBLE_EQ(k[2].Yaw, 190);
  const auto p = HeadTrackFile::parse("t,x,y,z\n0,0,0,0\n1,1,2,3\n", "p.csv", {});
  ASSERT_EQ(p.size(), 2u);
  EXPECT_DOUBLE_EQ(p[1].Position[2], 3);
  EXPECT_DOUBLE_EQ(p[1].Yaw, 0);
}

TEST(HeadTrackFile, FitPoseCsvOfAHeadSegment)
{
  std::string text = fitHeader;
  text += fitRow(1, 0.0, "pelvis", 0, 0, 0);
  text += fitRow(1, 0.0, "head", 0, 100, 0);
  text += fitRow(2, 0.01, "pelvis", 0, 0, 0);
  text += "2,0.01,head,0,0,2,,,,,,,,,,,,,\n"; // no pose in this frame
  text += fitRow(3, 0.02, "head", 30, 100, 200);
  HeadTrackFile::Options o;
  o.Segment = "head";
  o.Scale = 0.001;
  o.Up = "z";
  o.FacingYaw = 90; // at the static trial the subject faced the scene's -x
  o.Centre = { 0, 0, 0 };
  const auto k = HeadTrackFile::parse(text, "poses.csv", o);
  ASSERT_EQ(k.size(), 2u);
  EXPECT_DOUBLE_EQ(k[1].Time, 0.02);
  // Lab (x, y, z) mm -> scene (x, z, -y) m.
  EXPECT_NEAR(k[1].Position[0], 0.1, 1e-12);
  EXPECT_NEAR(k[1].Position[1], 1.5, 1e-12);
  EXPECT_NEAR(k[1].Position[2], -0.2, 1e-12);
  // A turn of 30 degrees about lab z (up) is a yaw of 30 degrees, on top of the facing yaw.
  EXPECT_NEAR(k[0].Yaw, 90, 1e-9);
  EXPECT_NEAR(k[1].Yaw, 120, 1e-9);
  EXPECT_NEAR(k[1].Pitch, 0, 1e-9);
  EXPECT_NEAR(k[1].Roll, 0, 1e-9);

  EXPECT_NE(error(text).find("head.csv: has several segments"), std::string::npos);
  o.Segment = "neck";
  EXPECT_NE(error(text, o).find("has no segment 'neck'"), std::string::npos);
}

TEST(HeadTrackFile, MarkerCsvOfHeadMarkers)
{
  // Plug-in Gait head markers (mm, lab z up) of a head at (0, 0, 1600) mm facing lab +y (the
  // scene's -z), turned by a degrees about lab z (to the left) in the second frame.
  auto row = [](int frame, double t, double a)
  {
    const double c = std::cos(a * Pi / 180), s = std::sin(a * Pi / 180);
    std::ostringstream o;
    o << std::setprecision(17) << frame << "," << t;
    for (const auto& m :
      { std::pair<double, double>{ -80, 100 }, { 80, 100 }, { -80, -100 }, { 80, -100 } })
    {
      o << "," << c * m.first - s * m.second << "," << s * m.first + c * m.second << ",1600";
    }
    o << ",1,2,3\n";
    return o.str();
  };
  std::string text = "# parallax-markers units=mm rate=100 first_frame=1\n"
                     "frame,time,LFHD_x,LFHD_y,LFHD_z,RFHD_x,RFHD_y,RFHD_z,LBHD_x,LBHD_y,LBHD_z,"
                     "RBHD_x,RBHD_y,RBHD_z,C7_x,C7_y,C7_z\n";
  text += row(1, 0.0, 0);
  text += "2,0.01,,,,80,100,1600,-80,-100,1600,80,-100,1600,1,2,3\n"; // LFHD missing
  text += row(3, 0.02, 30);
  HeadTrackFile::Options o;
  o.Up = "z";
  const auto k = HeadTrackFile::parse(text, "trial.csv", o);
  ASSERT_EQ(k.size(), 2u);
  EXPECT_NEAR(k[0].Position[1], 1.6, 1e-12);
  EXPECT_NEAR(k[0].Yaw, 0, 1e-9);
  EXPECT_NEAR(k[0].Pitch, 0, 1e-9);
  EXPECT_NEAR(k[0].Roll, 0, 1e-9);
  EXPECT_NEAR(k[1].Yaw, 30, 1e-9);
  EXPECT_DOUBLE_EQ(k[1].Time, 0.02);
  o.Markers = { { "LFHD", "RFHD", "LBHD", "HEAD" } };
  EXPECT_NE(
    error(text, o).find("line 2: the marker CSV has no column 'HEAD_x'"), std::string::npos);
}

TEST(HeadTrackFile, Errors)
{
  EXPECT_NE(error("").find("head.csv: is empty"), std::string::npos);
  EXPECT_NE(error("a,b\n1,2\n").find("head.csv: line 1: expected the header"), std::string::npos);
  EXPECT_NE(
    error("t,x,y,z\n0,0,0,0\n0,1,1,1\n").find("line 3: times must increase"), std::string::npos);
  EXPECT_NE(error("t,x,y,z\n0,0,zero,0\n").find("line 2: y: 'zero' is not a finite number"),
    std::string::npos);
  EXPECT_NE(
    error("t,x,y,z\n0,0,0\n").find("line 2: expected 4 values, found 3"), std::string::npos);
  HeadTrackFile::Options o;
  o.Up = "x";
  EXPECT_NE(error("t,x,y,z\n0,0,0,0\n", o).find("up axis"), std::string::npos);
  EXPECT_THROW(HeadTrackFile::read("/no/such/head.csv", {}), parallax::Error);
}

TEST(HeadTrackFile, SceneListenerFromATrajectory)
{
  const std::string dir = parallax::test::outputPath("");
  {
    std::ofstream f(dir + "walk.csv");
    f << "t,x,y,z,yaw,pitch,roll\n0,0,1.6,0,0,0,0\n2,1,1.6,0,90,0,0\n";
  }
  const auto s = parallax::SoundScene::parse(
    R"({"listener": {"trajectory": {"file": "walk.csv"}},
        "sources": [{"signal": {"type": "noise"}}]})",
    "scene.json",
    dir);
  ASSERT_EQ(s.Listener.size(), 2u);
  const auto mid = s.headPose(1.0);
  EXPECT_NEAR(mid.applyPoint({ 0, 0, 0 })[0], 0.5, 1e-12);
  const auto f = mid.applyDirection({ 0, 0, -1 });
  EXPECT_NEAR(std::atan2(-f[0], -f[2]) * 180 / Pi, 45, 1e-9);
  try
  {
    parallax::SoundScene::parse(R"({"listener": {"trajectory": {"file": "none.csv"}},
        "sources": [{"signal": {"type": "noise"}}]})",
      "scene.json",
      dir);
    FAIL() << "a missing trajectory file loaded";
  }
  catch (const parallax::Error& e)
  {
    EXPECT_NE(
      std::string(e.what()).find("none.csv: cannot open the head trajectory"), std::string::npos);
  }
}
