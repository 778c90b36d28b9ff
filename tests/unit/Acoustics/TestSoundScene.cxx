// SPDX-License-Identifier: GPL-3.0-or-later
// The scene's "sounds" section: parsing with errors naming the JSON path, the head trajectory,
// and rendering (an orbiting source moves between the ears; CTC gives loudspeaker feeds).
#include "pxAcousticsTestUtilities.h"

#include "pxError.h"
#include "pxHrtfAnalysis.h"
#include "pxSoundScene.h"

#include <gtest/gtest.h>

#include <cmath>

using parallax::SoundScene;

namespace
{
std::string parseError(const std::string& json)
{
  try
  {
    SoundScene::parse(json, "scene.parallax.json", "");
  }
  catch (const parallax::Error& e)
  {
    return e.what();
  }
  return "";
}
}

TEST(SoundScene, ParseErrorsNameThePath)
{
  EXPECT_NE(
    parseError("[1]").find("scene.parallax.json: sounds: expected an object"), std::string::npos);
  EXPECT_NE(parseError("{}").find("sounds.sources: expected a non-empty array"), std::string::npos);
  EXPECT_NE(parseError(R"({"sources": [{"position": [0, 0]}]})").find("sounds.sources[0]"),
    std::string::npos);
  EXPECT_NE(parseError(R"({"sources": [{"signal": {"type": "square"}}]})")
              .find("sounds.sources[0].signal.type: unknown signal type 'square'"),
    std::string::npos);
  EXPECT_NE(parseError(R"({"sample_rate": 10, "sources": [{"signal": {"type": "noise"}}]})")
              .find("sounds.sample_rate: must be between"),
    std::string::npos);
  EXPECT_NE(parseError(R"({"listener": {"keyframes": [{"time": 1}, {"time": 0.5}]},
    "sources": [{"signal": {"type": "noise"}}]})")
              .find("keyframe times must increase"),
    std::string::npos);
}

TEST(SoundScene, HeadTrajectory)
{
  const SoundScene s = SoundScene::parse(R"({"listener": {"keyframes": [
      {"time": 0, "position": [0, 1, 0], "yaw": 0}, {"time": 2, "position": [2, 1, 0], "yaw": 90}]},
      "sources": [{"signal": {"type": "noise"}}]})",
    "x",
    "");
  const auto mid = s.headPose(1.0);
  const auto p = mid.applyPoint({ 0, 0, 0 });
  EXPECT_NEAR(p[0], 1.0, 1e-12);
  EXPECT_NEAR(p[1], 1.0, 1e-12);
  // Yaw 45 degrees to the left: the head's forward (-z) points to (-sin45, 0, -cos45).
  const auto f = mid.applyDirection({ 0, 0, -1 });
  EXPECT_NEAR(f[0], -std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(f[2], -std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(s.headPose(5.0).applyPoint({ 0, 0, 0 })[0], 2.0, 1e-12);
}

TEST(SoundScene, OrbitingSourceMovesBetweenTheEars)
{
  PX_REQUIRE_KEMAR(0);
  // Noise orbiting once per second, counter-clockwise from the front: at 0.25 s on the left,
  // at 0.75 s on the right.
  const SoundScene s = SoundScene::parse(R"({"sample_rate": 44100, "duration": 1.0,
      "hrtf": ")" PARALLAX_KEMAR_SOFA R"(",
      "sources": [{"signal": {"type": "noise", "level_db": -20}, "position": [0, 0, 0],
                   "orbit": {"radius": 2, "period": 1}}]})",
    "x",
    "");
  const auto out = s.render(false, {}, nullptr);
  ASSERT_EQ(out.Channels.size(), 2u);
  ASSERT_EQ(out.frames(), 44100u);
  auto itdAt = [&](double t)
  {
    const int start = static_cast<int>(t * 44100) - 1024;
    return parallax::HrtfAnalysis::itdCrossCorrelation(
      out.Channels[0].data() + start, out.Channels[1].data() + start, 2048, 44100);
  };
  EXPECT_GT(itdAt(0.25), 0.4e-3);
  EXPECT_LT(itdAt(0.75), -0.4e-3);
  // A node that is not there is an error naming it.
  const SoundScene n =
    SoundScene::parse(R"({"sources": [{"node": "Nope", "signal": {"type": "sine"}}]})", "x", "");
  try
  {
    n.render(
      false, [](const std::string&) { return std::nullopt; }, nullptr);
    ADD_FAILURE() << "unknown node accepted";
  }
  catch (const parallax::Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("node 'Nope'"), std::string::npos);
  }
}
