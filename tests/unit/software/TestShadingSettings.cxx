// SPDX-License-Identifier: GPL-3.0-or-later
// The scene's shading section: parsing with errors that name the place, round trips through
// the scene file, and what the software pipeline takes from it.
#include "pxError.h"
#include "pxScene.h"
#include "pxSceneFile.h"
#include "pxShadingOverrides.h"
#include "pxShadingSettings.h"
#include "pxSoftwareOptions.h"
#include "pxSoftwareRenderer.h"
#include "pxSoftwareTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

using namespace parallax;

namespace
{
const char* const Example = R"({
  "specular": "blinn",
  "lights": [ { "type": "directional", "direction": [0, 1, 1], "frame": "world",
                "color": [1, 0.5, 0.25], "intensity": 0.75 },
              { "type": "point", "position": [0, 2, 0] } ],
  "clip_planes": [ { "normal": [0, 0, 1], "d": 0.5 } ],
  "objects": { "ball": { "material": { "ambient": 0.1, "diffuse": 0.7, "specular": 0.6,
                                       "specular_power": 40 },
                         "clip_planes": [ { "normal": [1, 0, 0], "d": 0, "enabled": false },
                                          { "normal": [0, 1, 0], "d": 1 } ] } } })";

std::string errorOf(const std::string& json)
{
  try
  {
    ShadingSettings::fromJson(json, "scene.parallax.json");
  }
  catch (const Error& e)
  {
    return e.what();
  }
  return "";
}
} // namespace

TEST(ShadingSettings, ParsesTheDocumentedExample)
{
  const ShadingSettings s = ShadingSettings::fromJson(Example, "test");
  EXPECT_EQ(s.highlight(), PhongReflection::Highlight::HalfVector);
  ASSERT_EQ(s.Lights.size(), 2u);
  EXPECT_EQ(s.Lights[0].Kind, SoftwareLight::Type::Directional);
  EXPECT_EQ(s.Lights[0].Space, SoftwareLight::Frame::World);
  EXPECT_EQ(s.Lights[0].Color, (std::array<double, 3>{ 1, 0.5, 0.25 }));
  EXPECT_EQ(s.Lights[0].Intensity, 0.75);
  EXPECT_EQ(s.Lights[1].Kind, SoftwareLight::Type::Point);
  EXPECT_EQ(s.Lights[1].Space, SoftwareLight::Frame::World);
  EXPECT_EQ(s.Lights[1].Vector, (Vec3{ 0, 2, 0 }));
  const auto* ball = s.object("ball");
  ASSERT_NE(ball, nullptr);
  EXPECT_EQ(*ball->Look.Ambient, 0.1);
  EXPECT_EQ(*ball->Look.SpecularPower, 40.0);
  EXPECT_FALSE(ball->Look.SpecularColor);
  // Enabled planes only, the scene's first.
  const auto planes = s.planesFor("ball");
  ASSERT_EQ(planes.size(), 2u);
  EXPECT_EQ(planes[0].Normal, (Vec3{ 0, 0, 1 }));
  EXPECT_EQ(planes[1].Normal, (Vec3{ 0, 1, 0 }));
  EXPECT_EQ(s.planesFor("other").size(), 1u);
  // Round trip through JSON.
  EXPECT_EQ(ShadingSettings::fromJson(s.toJson(), "again"), s);
}

TEST(ShadingSettings, CoefficientsFallBackToTheMaterialAndVtkDefaults)
{
  Material look;
  look.Specular = 0.4;
  look.SpecularPower = 12;
  look.Color = { 0.8, 0.3, 0.2 };
  ShadingMaterial none;
  const auto k0 = none.coefficients(look);
  EXPECT_EQ(k0.Ka, 0.0);
  EXPECT_EQ(k0.Kd, 1.0);
  EXPECT_EQ(k0.Ks, 0.4);
  EXPECT_EQ(k0.N, 12.0);
  // The highlight colour defaults to the object's colour, as vtkProperty::SetColor.
  EXPECT_EQ(k0.SpecularColor, (Color3{ 0.8, 0.3, 0.2 }));
  ShadingMaterial set;
  set.Ambient = 0.2;
  set.Specular = 0.9;
  set.SpecularColor = Color3{ 1, 0, 0 };
  const auto k1 = set.coefficients(look);
  EXPECT_EQ(k1.Ka, 0.2);
  EXPECT_EQ(k1.Ks, 0.9);
  EXPECT_EQ(k1.N, 12.0);
  EXPECT_EQ(k1.SpecularColor, (Color3{ 1, 0, 0 }));
}

TEST(ShadingSettings, BadInputNamesTheFileAndThePlace)
{
  auto has = [](const std::string& text, const std::string& part)
  { return text.find(part) != std::string::npos; };
  std::string e = errorOf(R"({"specular": "gouraud"})");
  EXPECT_TRUE(has(e, "scene.parallax.json") && has(e, "/extensions/shading/specular")) << e;
  e = errorOf(R"({"objects": {"ball": {"material": {"ambient": 2}}}})");
  EXPECT_TRUE(has(e, "/objects/ball/material/ambient") && has(e, "between 0 and 1")) << e;
  e = errorOf(R"({"objects": {"ball": {"material": {"colour": [1, 0, 0]}}}})");
  EXPECT_TRUE(has(e, "unknown key")) << e;
  e = errorOf(R"({"lights": [{"type": "spot", "direction": [0, 0, 1]}]})");
  EXPECT_TRUE(has(e, "/lights/0/type")) << e;
  e = errorOf(R"({"lights": [{"type": "point", "position": [0, 0, 1], "frame": "camera"}]})");
  EXPECT_TRUE(has(e, "/lights/0/frame")) << e;
  e = errorOf(R"({"clip_planes": [{"normal": [0, 0, 0]}]})");
  EXPECT_TRUE(has(e, "/clip_planes/0/normal") && has(e, "zero")) << e;
  e = errorOf(R"({"clip_planes": [{"normal": [0,0,1]}, {"normal": [0,0,1]}, {"normal": [0,0,1]},
    {"normal": [0,0,1]}, {"normal": [0,0,1]}, {"normal": [0,0,1]}, {"normal": [0,0,1]}]})");
  EXPECT_TRUE(has(e, "at most 6")) << e;
  e = errorOf("{not json");
  EXPECT_TRUE(has(e, "not JSON")) << e;
}

TEST(ShadingSettings, StoredInTheSceneFileNextToOtherExtensions)
{
  Scene scene;
  scene.Extensions["extensions"] = R"({"other": {"keep": true}})";
  const ShadingSettings s = ShadingSettings::fromJson(Example, "test");
  s.store(scene);
  const std::string path =
    std::string(PARALLAX_TEST_OUTPUT_DIR) + "/shading-settings.parallax.json";
  std::filesystem::create_directories(PARALLAX_TEST_OUTPUT_DIR);
  SceneFile::save(scene, path);
  const Scene loaded = SceneFile::load(path);
  EXPECT_EQ(ShadingSettings::fromScene(loaded), s);
  EXPECT_NE(loaded.Extensions.at("extensions").find("\"keep\""), std::string::npos);
  // Empty settings remove "shading" and keep the rest; nothing left removes the section.
  Scene copy = loaded;
  ShadingSettings().store(copy);
  EXPECT_TRUE(ShadingSettings::fromScene(copy).empty());
  EXPECT_NE(copy.Extensions.at("extensions").find("other"), std::string::npos);
  Scene bare;
  s.store(bare);
  ShadingSettings().store(bare);
  EXPECT_EQ(bare.Extensions.count("extensions"), 0u);
}

TEST(ShadingSettings, SoftwareMeshesTakeTheirCoefficientsAndPlanes)
{
  Scene scene;
  Node n;
  n.Name = "ball";
  n.Object.Type = ObjectSpec::Kind::Source;
  n.Object.Source = "sphere";
  scene.add(n);
  n.Name = "other";
  scene.add(n);
  ShadingSettings::fromJson(Example, "test").store(scene);
  SoftwareRenderer renderer;
  const auto meshes = renderer.meshes(scene);
  ASSERT_EQ(meshes.size(), 2u);
  EXPECT_EQ(*meshes[0].Shading.Diffuse, 0.7);
  EXPECT_EQ(meshes[0].ClipPlanes.size(), 2u);
  EXPECT_EQ(*meshes[0].Highlight, PhongReflection::Highlight::HalfVector);
  EXPECT_TRUE(meshes[1].Shading.empty());
  EXPECT_EQ(meshes[1].ClipPlanes.size(), 1u);
  SoftwareOptions options;
  ShadingSettings::fromScene(scene).applyTo(options);
  EXPECT_EQ(options.Highlight, PhongReflection::Highlight::HalfVector);
  EXPECT_EQ(options.Lights.size(), 2u);
}

TEST(ShadingSettings, HalfVectorAndReflectionVectorFollowTheSeedFormulas)
{
  // One directional light at L = (0, 0, 1) (towards the viewer side), viewer at infinity
  // V = (0, 0, 1), normal tilted by a in the x-z plane: R . V = cos 2a, N . H = cos a.
  const double a = 20.0 * M_PI / 180.0;
  const Vec3 n{ std::sin(a), 0, std::cos(a) };
  std::vector<SoftwareLight> lights{ SoftwareLight::directional(
    { 0, 0, 1 }, SoftwareLight::Frame::Camera) };
  PhongReflection::Coefficients k;
  k.Kd = 0.0;
  k.Ks = 1.0;
  k.N = 10;
  const PhongReflection rv(
    lights, Transform(), { 0, 0, 0 }, PhongReflection::Highlight::ReflectionVector, false);
  const PhongReflection nh(
    lights, Transform(), { 0, 0, 0 }, PhongReflection::Highlight::HalfVector, false);
  EXPECT_NEAR(rv.shade({ 0, 0, 0 }, n, k, { 1, 1, 1 })[0], std::pow(std::cos(2 * a), 10), 1e-12);
  EXPECT_NEAR(nh.shade({ 0, 0, 0 }, n, k, { 1, 1, 1 })[0], std::pow(std::cos(a), 10), 1e-12);
}

TEST(ShadingSettings, CommandLineOverridesGoIntoTheSection)
{
  Scene scene;
  Node n;
  n.Name = "ball";
  n.Object.Type = ObjectSpec::Kind::Source;
  n.Object.Source = "sphere";
  scene.add(n);
  Node group;
  group.Name = "group";
  scene.add(group);
  ShadingSettings::fromJson(Example, "test").store(scene);
  ShadingOverrides o;
  o.Highlight = PhongReflection::Highlight::ReflectionVector;
  o.Look.Ambient = 0.3;
  o.Look.SpecularPower = 8;
  o.Lights.push_back(ShadingOverrides::parseLight("point:1,2,3:0.5"));
  o.Lights.push_back(ShadingOverrides::parseLight("directional:0,0,1:world"));
  o.ClipPlanes.push_back(ClipPlane::parse("1,0,0,0"));
  o.applyTo(scene);
  const ShadingSettings s = ShadingSettings::fromScene(scene);
  EXPECT_EQ(s.highlight(), PhongReflection::Highlight::ReflectionVector);
  ASSERT_EQ(s.Lights.size(), 2u);
  EXPECT_EQ(s.Lights[0].Kind, SoftwareLight::Type::Point);
  EXPECT_EQ(s.Lights[0].Vector, (Vec3{ 1, 2, 3 }));
  EXPECT_EQ(s.Lights[0].Intensity, 0.5);
  EXPECT_EQ(s.Lights[1].Space, SoftwareLight::Frame::World);
  // The object keeps what the command line does not set.
  EXPECT_EQ(*s.object("ball")->Look.Ambient, 0.3);
  EXPECT_EQ(*s.object("ball")->Look.Diffuse, 0.7);
  EXPECT_EQ(*s.object("ball")->Look.SpecularPower, 8.0);
  EXPECT_EQ(s.object("group"), nullptr); // no object, no entry
  EXPECT_EQ(s.planesFor("ball").size(), 3u);
  // Errors name the option.
  for (const char* bad : { "spot:0,0,1",
         "point:1,2",
         "point:1,2,3:camera",
         "directional:0,0,0",
         "point:a,b,c",
         "point:1,2,3:500",
         "point:1,2,3:1:2" })
  {
    try
    {
      ShadingOverrides::parseLight(bad);
      ADD_FAILURE() << bad << " was accepted";
    }
    catch (const Error& e)
    {
      EXPECT_NE(std::string(e.what()).find("--light"), std::string::npos) << e.what();
    }
  }
  ShadingOverrides range;
  range.Look.Ambient = 2.0;
  EXPECT_THROW(range.applyTo(scene), Error);
  ShadingOverrides many;
  many.ClipPlanes.assign(5, ClipPlane::parse("0,0,1,0"));
  EXPECT_THROW(many.applyTo(scene), Error); // 3 + 5 > 6 for "ball"
}
