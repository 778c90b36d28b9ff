// SPDX-License-Identifier: GPL-3.0-or-later
// Listener head trajectories straight from motion-capture trials (TRC, C3D): a synthetic
// subject whose head (four Plug-in Gait markers) walks 10 cm and turns left by a known angle.
// The fitted head poses must give that yaw and path, and a source ahead of the subject at the
// start must end up on its right: the rendered ear signals' ITD changes sign to that of
// azimuth -90 degrees.
#include "pxAcousticsTestUtilities.h"

#include "pxC3DFile.h"
#include "pxError.h"
#include "pxHeadTrial.h"
#include "pxHrtfAnalysis.h"
#include "pxMarkerTrial.h"
#include "pxSoundScene.h"
#include "pxTrcFile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>

using parallax::HeadTrial;

namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr double Rate = 100;
constexpr std::size_t Frames = 161; // 1.6 s

/** The head's turn (degrees about lab +z, i.e. to the left) at time t: 0, ramp, 90. */
double turn(double t)
{
  const double u = std::clamp((t - 0.3) / 0.4, 0.0, 1.0);
  return 90.0 * (0.5 - 0.5 * std::cos(Pi * u));
}
/** Head centre in the lab (mm, z up): 10 cm along lab x over the trial. */
std::array<double, 3> centre(double t)
{
  return { 1000.0 + 100.0 * t / 1.6, 2000.0, 1600.0 };
}

/**
 * The subject faces lab +y (scene -z, yaw 0) at the start. Head-local marker positions (mm):
 * x right, y forward, z up; LFHD, RFHD, LBHD, RBHD and a vertex marker.
 */
parallax::MarkerTrial headTrial(bool withGap)
{
  const double local[5][3] = {
    { -70, 80, 0 }, { 70, 80, 0 }, { -60, -90, 0 }, { 60, -90, 0 }, { 0, 0, 110 }
  };
  parallax::MarkerTrial trial;
  trial.Rate = Rate;
  trial.Units = "mm";
  trial.resize(Frames, 5);
  trial.Labels = { "LFHD", "RFHD", "LBHD", "RBHD", "VERT" };
  trial.Descriptions.assign(5, "");
  for (std::size_t f = 0; f < Frames; ++f)
  {
    const double t = static_cast<double>(f) / Rate;
    const double a = turn(t) * Pi / 180;
    const auto c = centre(t);
    for (std::size_t m = 0; m < 5; ++m)
    {
      float* p = trial.position(f, m);
      p[0] = static_cast<float>(c[0] + std::cos(a) * local[m][0] - std::sin(a) * local[m][1]);
      p[1] = static_cast<float>(c[1] + std::sin(a) * local[m][0] + std::cos(a) * local[m][1]);
      p[2] = static_cast<float>(c[2] + local[m][2]);
      trial.Residuals[f * 5 + m] = 0.0f; // valid (resize() marks every sample invalid)
      if (withGap && m == 1 && f >= 40 && f < 60)
      {
        p[0] = p[1] = p[2] = std::numeric_limits<float>::quiet_NaN();
        trial.Residuals[f * 5 + m] = -1.0f;
      }
    }
  }
  return trial;
}

double itdMs(const parallax::SoundBuffer& b, double t0, double t1)
{
  const auto a = static_cast<std::size_t>(t0 * b.SampleRate);
  const auto n = static_cast<int>((t1 - t0) * b.SampleRate);
  const float* l = b.Channels[0].data() + a;
  const float* r = b.Channels[1].data() + a;
  return 1e3 * parallax::HrtfAnalysis::itdCrossCorrelation(l, r, n, b.SampleRate);
}
}

TEST(HeadTrial, FittedHeadTurnsByTheKnownAngle)
{
  if (!HeadTrial::available())
  {
    GTEST_SKIP() << "built without the Kinematics module";
  }
  const std::string trc = parallax::test::outputPath("head-turn.trc");
  const std::string c3d = parallax::test::outputPath("head-turn.c3d");
  parallax::writeTrc(trc, headTrial(true));
  parallax::writeC3D(c3d, parallax::makeC3DFile(headTrial(false)));
  for (const std::string& file : { trc, c3d })
  {
    HeadTrial::Options o;
    HeadTrial::parseSegmentArgument("markers LFHD,RFHD,LBHD,RBHD,VERT", o);
    const HeadTrial::Result r = HeadTrial::fit(file, o);
    EXPECT_TRUE(r.OrientationFromMarkers);
    EXPECT_EQ(r.Frames, Frames) << file;
    EXPECT_EQ(r.Fitted, Frames) << file; // the RFHD gap leaves 4 markers: still fitted
    EXPECT_LT(r.MeanRms, 0.01) << file;  // float coordinates, mm
    for (const auto& k : r.Keyframes)
    {
      const auto c = centre(k.Time);
      const double a = turn(k.Time) * Pi / 180;
      EXPECT_NEAR(k.Yaw, turn(k.Time), 1e-3) << file << " t " << k.Time;
      EXPECT_NEAR(k.Pitch, 0, 1e-3);
      EXPECT_NEAR(k.Roll, 0, 1e-3);
      // Scene = (x, z, -y) in metres; the head centre is the markers' centroid, head-local
      // (0, -4, 22) mm, turning with the head.
      EXPECT_NEAR(k.Position[0], (c[0] + 4 * std::sin(a)) / 1000, 2e-5) << file << " t " << k.Time;
      EXPECT_NEAR(k.Position[1], (c[2] + 22) / 1000, 2e-5);
      EXPECT_NEAR(k.Position[2], -(c[1] - 4 * std::cos(a)) / 1000, 2e-5);
    }
  }
  // Three markers without the Plug-in Gait set: orientation from --head-facing at the start.
  HeadTrial::Options o;
  HeadTrial::parseSegmentArgument("markers LFHD, RBHD, VERT", o);
  o.FacingYaw = 0;
  const HeadTrial::Result r = HeadTrial::fit(c3d, o);
  EXPECT_FALSE(r.OrientationFromMarkers);
  ASSERT_EQ(r.Keyframes.size(), Frames);
  EXPECT_NEAR(r.Keyframes.back().Yaw, 90, 1e-3);
  EXPECT_NEAR(r.Keyframes[50].Yaw, turn(0.5), 1e-3);
  // A segment-definition file as `parallax fit` takes it.
  const std::string seg = parallax::test::outputPath("head-segments.json");
  {
    std::ofstream f(seg);
    f << R"({"segments": [{"name": "pelvis", "markers": ["LFHD", "RFHD", "VERT"]},
                         {"name": "head", "markers": ["LFHD", "RFHD", "LBHD", "RBHD"]}]})";
  }
  HeadTrial::Options s;
  HeadTrial::parseSegmentArgument(seg, s);
  const HeadTrial::Result fromFile = HeadTrial::fit(trc, s);
  EXPECT_EQ(fromFile.Segment, "head");
  EXPECT_NEAR(fromFile.Keyframes.back().Yaw, 90, 1e-3);
}

TEST(HeadTrial, SourceAheadEndsOnTheRightEar)
{
  PX_REQUIRE_KEMAR(48000);
  if (!HeadTrial::available())
  {
    GTEST_SKIP() << "built without the Kinematics module";
  }
  const std::string trc = parallax::test::outputPath("head-turn-scene.trc");
  parallax::writeTrc(trc, headTrial(false));
  // A source 2 m ahead of the subject's start (scene -z), at the head centre's height.
  const auto s = parallax::SoundScene::parse(R"({"duration": 1.6,
      "listener": {"trajectory": {"file": "head-turn-scene.trc",
                                  "markers": ["LFHD", "RFHD", "LBHD", "RBHD"]}},
      "sources": [{"signal": {"type": "noise", "level_db": -20},
                   "position": [1.0, 1.6, -4.0]}]})",
    "scene.json",
    parallax::test::outputPath(""));
  ASSERT_EQ(s.Listener.size(), Frames);
  const parallax::SoundBuffer b = s.render(false, {}, nullptr);
  const int left90 = kemarSet->nearest(-90, 0);
  const double expected = 1e3 * parallax::HrtfAnalysis::itdCrossCorrelation(kemarSet->ir(left90, 0),
                                  kemarSet->ir(left90, 1),
                                  kemarSet->taps(),
                                  kemarSet->sampleRate());
  const double before = itdMs(b, 0.05, 0.3);
  const double after = itdMs(b, 0.8, 1.55);
  std::cout << "head turned 90 deg left by the fitted trial: ITD " << before << " ms before, "
            << after << " ms after (KEMAR at -90 deg: " << expected << " ms)\n";
  EXPECT_NEAR(before, 0.0, 0.05); // ahead: both ears at once
  EXPECT_LT(after, -0.5);         // turned left by 90: the source is on the right
  EXPECT_NEAR(after, expected, 0.05);
}

TEST(HeadTrial, Errors)
{
  if (!HeadTrial::available())
  {
    GTEST_SKIP() << "built without the Kinematics module";
  }
  const std::string trc = parallax::test::outputPath("head-turn-errors.trc");
  parallax::writeTrc(trc, headTrial(false));
  auto what = [&](const std::string& segment, const std::string& file)
  {
    try
    {
      HeadTrial::Options o;
      HeadTrial::parseSegmentArgument(segment, o);
      HeadTrial::fit(file, o);
    }
    catch (const parallax::Error& e)
    {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(what("markers LFHD,RFHD,NOSE", trc).find("has no marker 'NOSE'"), std::string::npos);
  EXPECT_NE(what("markers LFHD,RFHD", trc).find("at least 3 markers"), std::string::npos);
  EXPECT_NE(what("no-such-segments.json", trc).find("neither"), std::string::npos);
  EXPECT_NE(what("markers LFHD,RFHD,VERT", "/no/such/trial.c3d").find("/no/such/trial.c3d"),
    std::string::npos);
}
