// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxDisplayConfiguration.h"
#include "pxError.h"
#include "pxViewerSetup.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace parallax;

namespace
{
std::string errorOf(const std::string& text)
{
  try
  {
    DisplayConfiguration::parse(text, "d.json");
  }
  catch (const Error& e)
  {
    return e.what();
  }
  return "";
}

std::string oneScreen(const std::string& screen, const std::string& extra = "")
{
  return R"({"name": "t", )" + extra + R"("screens": [)" + screen + "]}";
}
} // namespace

TEST(DisplayConfiguration, BundledConfigurationsLoad)
{
  for (const char* name : { "monitor", "workbench", "cave4", "cave5" })
  {
    const auto d =
      DisplayConfiguration::load(std::string(PARALLAX_DISPLAYS_DIR) + "/" + name + ".json");
    EXPECT_FALSE(d.Screens.empty()) << name;
    for (const auto& s : d.Screens)
    {
      // Every screen faces the room's inside: a viewer near the centre is in front.
      const Vec3 viewer = std::string(name) == "monitor"     ? Vec3{ 0, 0, 0.6 }
                          : std::string(name) == "workbench" ? Vec3{ 0, 1.7, 1.4 }
                                                             : Vec3{ 0, 1.7, 0 };
      EXPECT_GT(s.distance(viewer), 0.0) << name << "/" << s.Name;
    }
  }
  const auto cave = DisplayConfiguration::load(std::string(PARALLAX_DISPLAYS_DIR) + "/cave5.json");
  EXPECT_EQ(cave.Screens.size(), 5u);
  EXPECT_DOUBLE_EQ(cave.Screens[0].width(), 3.0);
}

TEST(DisplayConfiguration, ErrorsNameTheKeyPath)
{
  const std::string good =
    R"({"name": "s", "lower_left": [0,0,0], "lower_right": [1,0,0], "upper_left": [0,1,0]})";
  EXPECT_EQ(errorOf(oneScreen(good)), "");
  EXPECT_NE(errorOf(R"({"name": "t"})").find("at /screens: missing"), std::string::npos);
  EXPECT_NE(
    errorOf(
      oneScreen(
        R"({"name": "s", "lower_left": [0,0,0], "lower_right": [1,0,0], "upper_left": [0.3,1,0]})"))
      .find("at /screens/0: the corners are not rectangular"),
    std::string::npos);
  EXPECT_NE(
    errorOf(
      oneScreen(
        R"({"name": "s", "lower_left": [0,0,0], "lower_right": [0,0,0], "upper_left": [0,1,0]})"))
      .find("zero area"),
    std::string::npos);
  EXPECT_NE(
    errorOf(
      oneScreen(
        R"({"name": "s", "lower_left": [0,0], "lower_right": [1,0,0], "upper_left": [0,1,0]})"))
      .find("at /screens/0/lower_left: must be [x, y, z]"),
    std::string::npos);
  EXPECT_NE(errorOf(oneScreen(R"({"name": "s", "lower_right": [1,0,0], "upper_left": [0,1,0]})"))
              .find("at /screens/0/lower_left: missing"),
    std::string::npos);
  EXPECT_NE(
    errorOf(oneScreen(good, R"("near": 2, "far": 1, )")).find("at /far"), std::string::npos);
  EXPECT_NE(errorOf(oneScreen(good + "," + good)).find("used twice"), std::string::npos);
  EXPECT_NE(errorOf(oneScreen(good, R"("ipd": -1, )")).find("at /ipd"), std::string::npos);
  // JSON has no NaN literal; a NaN-producing value is rejected as invalid JSON.
  EXPECT_NE(
    errorOf(
      oneScreen(
        R"({"name": "s", "lower_left": [NaN,0,0], "lower_right": [1,0,0], "upper_left": [0,1,0]})"))
      .find("not valid JSON"),
    std::string::npos);
}

TEST(ViewerSetup, SceneSectionsWithOverridesAndErrors)
{
  const auto setup = ViewerSetup::fromSceneSections(
    R"({"configuration": "cave4", "stereo": "anaglyph", "screen": "left", "ipd": 0.07, "near": 0.1})",
    R"({"position": [0, 1.7, 0.2], "yaw": 15})",
    "s.parallax.json",
    "/tmp");
  EXPECT_EQ(setup.Display.Screens.size(), 4u);
  EXPECT_EQ(setup.ScreenName, "left");
  EXPECT_DOUBLE_EQ(setup.Display.Ipd, 0.07);
  EXPECT_DOUBLE_EQ(setup.Display.Near, 0.1);
  EXPECT_TRUE(setup.HasHead);
  EXPECT_DOUBLE_EQ(setup.Head.Yaw, 15);
  auto error = [](const std::string& display)
  {
    try
    {
      ViewerSetup::fromSceneSections(display, "", "s.parallax.json", "/tmp");
    }
    catch (const Error& e)
    {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error(R"({"configuration": "cave4", "screen": "ceiling"})").find("no screen 'ceiling'"),
    std::string::npos);
  EXPECT_NE(
    error(R"({"configuration": "cave4", "ipd": 3})").find("/display/ipd"), std::string::npos);
  EXPECT_NE(
    error(R"({"configuration": "cave4", "colour": 3})").find("unknown key"), std::string::npos);
}

TEST(DisplayConfiguration, FitToDisplayCentresTheScene)
{
  const auto d = DisplayConfiguration::load(std::string(PARALLAX_DISPLAYS_DIR) + "/monitor.json");
  const double bounds[6] = { 10, 14, 0, 2, -1, 1 }; // centre (12, 1, 0), radius sqrt(24)/2
  const Transform t = d.fitToDisplay(bounds);
  const Vec3 c = t.applyPoint({ 12, 1, 0 });
  EXPECT_NEAR(c[0], 0.0, 1e-12);
  EXPECT_NEAR(c[1], 0.0, 1e-12);
  const Vec3 corner = t.applyPoint({ 14, 2, 1 });
  const double r = std::sqrt(corner[0] * corner[0] + corner[1] * corner[1] + corner[2] * corner[2]);
  EXPECT_NEAR(r, 0.4 * 0.30, 1e-12) << "radius 0.4 x the smallest screen side";
}
