// SPDX-License-Identifier: GPL-3.0-or-later
// Source directivity: the first-order patterns' gains (on axis 1, 90 degrees alpha, 180
// degrees 2 alpha - 1) against the formula, the same gains in rendered ear signals (a source
// turned towards, sideways and away from the listener), and the scene file's directivity.
#include "pxAcousticsTestUtilities.h"

#include "pxDirectivity.h"
#include "pxError.h"
#include "pxHrtfLookup.h"
#include "pxOfflineRenderer.h"
#include "pxSoundScene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using parallax::Directivity;
using parallax::Vec3;

namespace
{
double energy(const parallax::SoundBuffer& b)
{
  double e = 0;
  for (const auto& c : b.Channels)
  {
    for (float v : c)
    {
      e += static_cast<double>(v) * v;
    }
  }
  return e;
}
}

TEST(Directivity, PatternGains)
{
  struct Case
  {
    const char* Name;
    double Alpha;
  };
  for (const Case c : { Case{ "omni", 1.0 },
         Case{ "subcardioid", 0.7 },
         Case{ "cardioid", 0.5 },
         Case{ "supercardioid", 0.37 },
         Case{ "hypercardioid", 0.25 },
         Case{ "figure8", 0.0 } })
  {
    const Directivity d = Directivity::pattern(c.Name, { 0, 0, 2 });
    EXPECT_DOUBLE_EQ(d.Alpha, c.Alpha) << c.Name;
    EXPECT_NEAR(d.Axis[2], 1.0, 1e-15) << "axis normalised";
    // Listener on the axis, at 90 degrees and behind (the source at the origin).
    EXPECT_NEAR(d.gain({ 0, 0, 0 }, { 0, 0, 3 }), 1.0, 1e-12) << c.Name;
    EXPECT_NEAR(d.gain({ 0, 0, 0 }, { 5, 0, 0 }), c.Alpha, 1e-12) << c.Name;
    EXPECT_NEAR(d.gain({ 0, 0, 0 }, { 0, 0, -1 }), 2 * c.Alpha - 1, 1e-12) << c.Name;
    EXPECT_NEAR(d.gainAt(180), 2 * c.Alpha - 1, 1e-12) << c.Name;
    EXPECT_NEAR(d.gainAt(60), c.Alpha + (1 - c.Alpha) * 0.5, 1e-12) << c.Name;
  }
  // A cardioid's rear null, a sub-cardioid's -8 dB at the back.
  EXPECT_NEAR(Directivity::pattern("cardioid", { 1, 0, 0 }).gainAt(180), 0.0, 1e-12);
  EXPECT_NEAR(20 * std::log10(Directivity::pattern("subcardioid", { 1, 0, 0 }).gainAt(180)),
    20 * std::log10(0.4),
    1e-9);
  EXPECT_THROW(Directivity::pattern("shotgun", { 0, 0, 1 }), parallax::Error);
  EXPECT_THROW(Directivity::pattern("cardioid", { 0, 0, 0 }), parallax::Error);
  EXPECT_THROW(Directivity::firstOrder(1.5, { 0, 0, 1 }), parallax::Error);
}

TEST(Directivity, RenderedGainFollowsTheOrientation)
{
  PX_REQUIRE_KEMAR(48000);
  const parallax::HrtfLookup lookup(*kemarSet);
  std::mt19937 rng(3);
  std::normal_distribution<float> g(0.0f, 0.2f);
  parallax::OfflineRenderer::Source src;
  src.Signal.resize(9600);
  for (auto& v : src.Signal)
  {
    v = g(rng);
  }
  // In front of the listener (who looks along -z), 2 m away.
  src.Position = [](double) { return Vec3{ 0, 0, -2 }; };
  parallax::BinauralRenderer::Settings settings;
  auto rendered = [&](const char* pattern, const Vec3& axis)
  {
    parallax::OfflineRenderer::Source s = src;
    s.Pattern = Directivity::pattern(pattern, axis);
    return energy(parallax::OfflineRenderer::renderBinaural(lookup, { s }, {}, 0, settings));
  };
  const double omni = rendered("omni", { 0, 0, 1 });
  ASSERT_GT(omni, 0);
  for (const auto& [name, alpha] : { std::pair<const char*, double>{ "cardioid", 0.5 },
         std::pair<const char*, double>{ "subcardioid", 0.7 } })
  {
    // Facing the listener (+z), sideways (+x) and away (-z): pressure gains 1, alpha, 2a - 1.
    EXPECT_NEAR(rendered(name, { 0, 0, 1 }) / omni, 1.0, 1e-5) << name;
    EXPECT_NEAR(rendered(name, { 1, 0, 0 }) / omni, alpha * alpha, 1e-4) << name;
    const double back = (2 * alpha - 1) * (2 * alpha - 1);
    EXPECT_NEAR(rendered(name, { 0, 0, -1 }) / omni, back, 1e-4 + 1e-4 * back) << name;
  }
}

TEST(Directivity, SceneFile)
{
  const auto s = parallax::SoundScene::parse(R"({"sources": [
      {"signal": {"type": "noise"}, "directivity": {"pattern": "cardioid", "axis": [1, 0, 0]}},
      {"signal": {"type": "noise"}, "directivity": {"alpha": 0.8}},
      {"signal": {"type": "noise"}}]})",
    "s.json",
    "");
  ASSERT_EQ(s.Sources.size(), 3u);
  EXPECT_DOUBLE_EQ(s.Sources[0].Pattern.Alpha, 0.5);
  EXPECT_DOUBLE_EQ(s.Sources[0].Pattern.Axis[0], 1.0);
  EXPECT_DOUBLE_EQ(s.Sources[1].Pattern.Alpha, 0.8);
  EXPECT_DOUBLE_EQ(s.Sources[1].Pattern.Axis[2], 1.0);
  EXPECT_TRUE(s.Sources[2].Pattern.omnidirectional());
  auto error = [](const std::string& json)
  {
    try
    {
      parallax::SoundScene::parse(json, "bad.json", "");
    }
    catch (const parallax::Error& e)
    {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(
    error(R"({"sources": [{"signal": {"type": "noise"}, "directivity": {"pattern": "x"}}]})")
      .find("bad.json: sounds.sources[0].directivity.pattern: unknown pattern 'x'"),
    std::string::npos);
  EXPECT_NE(error(R"({"sources": [{"signal": {"type": "noise"}, "directivity": {"alpha": 2}}]})")
              .find("sources[0].directivity.alpha: must be between"),
    std::string::npos);
  EXPECT_NE(
    error(R"({"sources": [{"signal": {"type": "noise"}, "directivity": {"axis": [0, 0, 0]}}]})")
      .find("directivity.axis: must not be zero"),
    std::string::npos);
}
