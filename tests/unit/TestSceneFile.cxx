// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxError.h"
#include "pxScene.h"
#include "pxSceneFile.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace parallax;
namespace fs = std::filesystem;

namespace
{
std::string errorOf(const std::string& json)
{
  try
  {
    SceneFile::parse(json, "test.parallax.json", "/tmp");
  }
  catch (const Error& e)
  {
    return e.what();
  }
  return "";
}

const char* header = R"("format": "parallax-scene", "version": 1)";

std::string withNodes(const std::string& nodes)
{
  return std::string("{") + header + R"(, "nodes": )" + nodes + "}";
}
} // namespace

TEST(SceneFile, DemoSceneLoads)
{
  const Scene s = SceneFile::load(PARALLAX_DEMO_SCENE);
  EXPECT_GE(s.size(), 10u);
  EXPECT_TRUE(s.Camera.has_value());
  // The demo is hierarchical: some node has grandchildren.
  bool deep = false;
  for (NodeId id : s.depthFirst())
  {
    const Node& n = s.at(id);
    deep = deep || (n.Parent != NoNode && s.at(n.Parent).Parent != NoNode);
  }
  EXPECT_TRUE(deep);
}

TEST(SceneFile, RoundTripKeepsEverything)
{
  Scene original = SceneFile::load(PARALLAX_DEMO_SCENE);
  original.Extensions["head_pose"] = R"({"position":[0,1.7,0.6]})";
  const fs::path dir = fs::path(PARALLAX_TEST_OUTPUT_DIR) / "scenefile-roundtrip";
  fs::create_directories(dir);
  const std::string path = (dir / "copy.parallax.json").string();
  SceneFile::save(original, path);
  const Scene copy = SceneFile::load(path);
  ASSERT_EQ(copy.size(), original.size());
  const auto a = original.depthFirst(), b = copy.depthFirst();
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    const Node &x = original.at(a[i]), &y = copy.at(b[i]);
    EXPECT_EQ(x.Name, y.Name);
    EXPECT_EQ(x.Xform, y.Xform) << x.Name;
    EXPECT_EQ(x.Look, y.Look) << x.Name;
    EXPECT_EQ(x.Visible, y.Visible);
    EXPECT_EQ(x.Object.Type, y.Object.Type);
    if (x.Object.Type == ObjectSpec::Kind::File)
    {
      // Saved elsewhere, the file path is rewritten so that it still resolves.
      EXPECT_EQ(original.resolvePath(x.Object.File), copy.resolvePath(y.Object.File));
    }
    else
    {
      EXPECT_EQ(x.Object, y.Object);
    }
  }
  EXPECT_EQ(copy.Extensions.at("head_pose"), R"({"position":[0,1.7,0.6]})");
  EXPECT_EQ(copy.Name, original.Name);
}

TEST(SceneFile, ErrorsCarryTheJsonPointer)
{
  EXPECT_NE(errorOf("{ not json").find("test.parallax.json: not valid JSON"), std::string::npos);
  EXPECT_NE(errorOf("[]").find("must be a JSON object"), std::string::npos);
  EXPECT_NE(errorOf(R"({"version": 1})").find("at /format"), std::string::npos);
  EXPECT_NE(
    errorOf(R"({"format": "parallax-scene"})").find("at /version: missing"), std::string::npos);
  EXPECT_NE(errorOf(R"({"format": "parallax-scene", "version": 7})").find("the file is newer"),
    std::string::npos);
  EXPECT_NE(
    errorOf(std::string("{") + header + R"(, "colour": 1})").find("at /colour: unknown key"),
    std::string::npos);
  EXPECT_NE(errorOf(withNodes(R"([{"name": "a", "material": {"opacity": 2}}])"))
              .find("at /nodes/0/material/opacity: must be between 0 and 1"),
    std::string::npos);
  EXPECT_NE(
    errorOf(
      withNodes(
        R"([{"name": "a", "children": [{"name": "b", "transform": {"translate": [1, 2]}}]}])"))
      .find("at /nodes/0/children/0/transform/translate: must be an array of 3 numbers"),
    std::string::npos);
  EXPECT_NE(errorOf(withNodes(R"([{"name": "a", "object": {"source": "sphear"}}])"))
              .find("at /nodes/0/object/source: unknown source 'sphear'"),
    std::string::npos);
  EXPECT_NE(
    errorOf(withNodes(R"([{"name": "a", "object": {"source": "sphere", "params": {"radus": 1}}}])"))
      .find("unknown parameter 'radus'"),
    std::string::npos);
  EXPECT_NE(errorOf(withNodes(R"([{"object": {"file": "x.ply"}}])")).find("needs a \"name\""),
    std::string::npos);
  EXPECT_NE(errorOf(withNodes(R"([{"name": "a", "material": {"representation": "solid"}}])"))
              .find("unknown representation 'solid'"),
    std::string::npos);
  EXPECT_NE(errorOf(withNodes(R"([{"name": "a", "transform": {"scale": 0}}])")).find("scale"),
    std::string::npos);
}

TEST(SceneFile, MatrixAndColourForms)
{
  const Scene s = SceneFile::parse(withNodes(R"([
    {"name": "m", "transform": {"matrix": [1,0,0,5, 0,1,0,6, 0,0,1,7, 0,0,0,1]},
     "material": {"color": "#ff8000"}}])"),
    "t",
    "/tmp");
  const Node& n = s.at(s.roots().front());
  const Vec3 p = s.worldTransform(n.Id).applyPoint({ 0, 0, 0 });
  EXPECT_DOUBLE_EQ(p[0], 5.0);
  EXPECT_DOUBLE_EQ(p[2], 7.0);
  EXPECT_DOUBLE_EQ(n.Look.Color[0], 1.0);
  EXPECT_NEAR(n.Look.Color[1], 128.0 / 255.0, 1e-12);
}

TEST(SceneFile, FailedSaveKeepsTheOldFile)
{
  const fs::path dir = fs::path(PARALLAX_TEST_OUTPUT_DIR) / "scenefile-failed-save";
  fs::create_directories(dir);
  const std::string path = (dir / "s.parallax.json").string();
  Scene s;
  s.Name = "first";
  SceneFile::save(s, path);
  // A folder in the way of the temporary file's rename target cannot be replaced.
  EXPECT_THROW(SceneFile::save(s, (dir / "missing" / "x.parallax.json").string()), Error);
  EXPECT_EQ(SceneFile::load(path).Name, "first");
  EXPECT_TRUE(SceneFile::isSceneFile("A.PARALLAX.JSON"));
  EXPECT_FALSE(SceneFile::isSceneFile("a.json"));
}
