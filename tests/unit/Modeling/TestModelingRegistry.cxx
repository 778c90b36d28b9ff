// SPDX-License-Identifier: GPL-3.0-or-later
// Parallax::Modeling in the shared registries: the "boolean" and "implicit_clip" filters, the
// teapot and implicit procedural sources and the scene's "csg" objects, against analytic
// volumes and areas; scenes saved and loaded again.
#include "pxCsgTree.h"
#include "pxError.h"
#include "pxFilterRegistry.h"
#include "pxGeometryCache.h"
#include "pxMeshBoolean.h"
#include "pxMeshMeasures.h"
#include "pxModelingRegistration.h"
#include "pxProceduralSources.h"
#include "pxScene.h"
#include "pxSceneFile.h"

#include <vtkDataSetSurfaceFilter.h>
#include <vtkMassProperties.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>
#include <vtkUnstructuredGrid.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace parallax;

namespace
{
constexpr double Pi = 3.14159265358979323846;

class ModelingRegistry : public ::testing::Test
{
protected:
  void SetUp() override { registerModelingExtensions(); }
};

vtkSmartPointer<vtkPolyData> unitCube()
{
  const double c[3] = { 0.5, 0.5, 0.5 };
  const double s[3] = { 1, 1, 1 };
  return makeCsgBox(c, s);
}

double volumeOf(vtkDataObject* data)
{
  auto* poly = vtkPolyData::SafeDownCast(data);
  EXPECT_NE(poly, nullptr);
  return poly ? measureMesh(poly).Volume : 0.0;
}

double areaOf(vtkDataObject* data)
{
  vtkNew<vtkDataSetSurfaceFilter> surface;
  surface->SetInputData(data);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(surface->GetOutputPort());
  vtkNew<vtkMassProperties> mass;
  mass->SetInputConnection(triangles->GetOutputPort());
  mass->Update();
  return mass->GetSurfaceArea();
}
} // namespace

TEST_F(ModelingRegistry, BooleanFilterWithBoxOperandMatchesAnalyticVolumes)
{
  const FilterRegistry& filters = FilterRegistry::instance();
  ASSERT_NE(filters.find("boolean"), nullptr);
  FilterParameters p;
  p.Strings["operand"] = "box";
  p.Numbers["center"] = { 1, 1, 1 }; // [0.5, 1.5]^3: overlaps the unit cube in 1/8
  const std::pair<const char*, double> expected[] = {
    { "union", 2.0 - 0.125 }, { "intersection", 0.125 }, { "difference", 0.875 }
  };
  for (const auto& [op, volume] : expected)
  {
    p.Strings["operation"] = op;
    auto out = filters.apply("boolean", p, unitCube());
    EXPECT_NEAR(volumeOf(out), volume, 1e-12) << op;
    EXPECT_TRUE(measureMesh(vtkPolyData::SafeDownCast(out)).closed()) << op;
  }
}

TEST_F(ModelingRegistry, BooleanFilterSphereOperandAndErrors)
{
  const FilterRegistry& filters = FilterRegistry::instance();
  FilterParameters p;
  p.Strings["operation"] = "difference";
  p.Numbers["center"] = { 0.5, 0.5, 0.5 };
  p.Numbers["radius"] = { 0.3 };
  p.Numbers["resolution"] = { 64 };
  auto out = filters.apply("boolean", p, unitCube());
  // The cube minus the inscribed polyhedral ball: 1 - V(ball mesh), the ball close to 4/3 pi r^3.
  const double ball = 4.0 / 3.0 * Pi * 0.027;
  EXPECT_NEAR(volumeOf(out), 1.0 - ball, 0.01 * ball);
  EXPECT_LT(volumeOf(out), 1.0 - 0.98 * ball);

  // Open input: the error names the problem.
  vtkNew<vtkPlaneSource> plane;
  plane->Update();
  try
  {
    filters.apply("boolean", p, plane->GetOutput());
    FAIL() << "an open surface was accepted";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("not closed"), std::string::npos) << e.what();
  }
  // A missing operand file names the file.
  p.Strings["operand"] = "file";
  p.Strings["file"] = "/no/such/solid.stl";
  try
  {
    filters.apply("boolean", p, unitCube());
    FAIL() << "a missing operand file was accepted";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("/no/such/solid.stl"), std::string::npos) << e.what();
  }
  EXPECT_NE(filters.validate("boolean", { {}, { { "operation", "xor" } } }), "");
}

TEST_F(ModelingRegistry, ImplicitClipKeepsTheDiscOfAPlane)
{
  vtkNew<vtkPlaneSource> plane; // the unit square around the origin, finely divided
  plane->SetOrigin(-0.5, -0.5, 0);
  plane->SetPoint1(0.5, -0.5, 0);
  plane->SetPoint2(-0.5, 0.5, 0);
  plane->SetResolution(200, 200);
  plane->Update();
  FilterParameters p;
  p.Strings["shape"] = R"({"primitive": "sphere", "center": [0, 0, 0], "radius": 0.4})";
  auto inside = FilterRegistry::instance().apply("implicit_clip", p, plane->GetOutput());
  EXPECT_NEAR(areaOf(inside), Pi * 0.16, 0.002);
  p.Numbers["inside"] = { 0 };
  auto outside = FilterRegistry::instance().apply("implicit_clip", p, plane->GetOutput());
  EXPECT_NEAR(areaOf(outside), 1.0 - Pi * 0.16, 0.002);
  p.Strings["shape"] = R"({"primitive": "blob"})";
  EXPECT_THROW(FilterRegistry::instance().apply("implicit_clip", p, plane->GetOutput()), Error);
}

TEST_F(ModelingRegistry, TeapotAndImplicitSources)
{
  ASSERT_NE(ProceduralSources::find("teapot"), nullptr);
  auto teapot = ProceduralSources::create("teapot", { { "resolution", { 4 } } });
  EXPECT_EQ(teapot->GetNumberOfPolys(), 32 * 4 * 4 * 2); // 32 patches, 2 triangles per quad
  EXPECT_NE(ProceduralSources::validate("teapot", { { "resolution", { 0 } } }), "");
  EXPECT_THROW(ProceduralSources::create("teapot", { { "resolution", { 2.5 } } }), Error);

  // Rounded box of edge 1 and rounding 0.1: inner box + slabs + quarter cylinders + corners.
  auto box =
    ProceduralSources::create("rounded_box", { { "rounding", { 0.1 } }, { "resolution", { 96 } } });
  const double a = 0.8, r = 0.1;
  const double v = a * a * a + 3 * 2 * r * a * a + Pi * r * r * 3 * a + 4.0 / 3.0 * Pi * r * r * r;
  const MeshMeasures m = measureMesh(box);
  EXPECT_TRUE(m.closed());
  EXPECT_NEAR(m.Volume, v, 0.005 * v);
  EXPECT_THROW(ProceduralSources::create("rounded_box", { { "rounding", { 0.6 } } }), Error);

  auto blend = ProceduralSources::create("implicit_blend", {});
  const MeshMeasures b = measureMesh(blend);
  EXPECT_TRUE(b.closed());
  // The smooth union holds the sphere and the torus (minus their overlap) and a little more.
  const double sphere = 4.0 / 3.0 * Pi * 0.216, torus = 2 * Pi * Pi * 0.8 * 0.04;
  EXPECT_GT(b.Volume, sphere);
  EXPECT_LT(b.Volume, sphere + torus + 0.3);
}

TEST_F(ModelingRegistry, CsgSceneObjectIsEvaluatedSavedAndReloaded)
{
  const std::string text = R"({
    "format": "parallax-scene", "version": 1,
    "nodes": [
      {"name": "part", "object": {"csg": {"op": "difference", "children": [
        {"op": "union", "children": [
          {"primitive": "box", "center": [0.5, 0.5, 0.5], "size": [1, 1, 1]},
          {"source": "cube", "params": {"center": [1, 1, 1]}}]},
        {"file": "cube_a.off", "transform": {"translate": [0.5, 0.5, -0.5]}}]}}},
      {"name": "pot", "object": {"source": "teapot", "params": {"resolution": 3}}}
    ]})";
  const std::string dir = std::string(PARALLAX_TEST_DATA_DIR) + "/Modeling";
  Scene scene = SceneFile::parse(text, "csg.parallax.json", dir);
  ASSERT_EQ(scene.roots().size(), 2u);
  const Node& part = scene.at(scene.roots()[0]);
  EXPECT_EQ(part.Object.Type, ObjectSpec::Kind::Source);
  EXPECT_EQ(part.Object.Source, "csg");
  // (unit cube u [0.5,1.5]^3) minus [0.5,1.5]x[0.5,1.5]x[-0.5,0.5]: the subtrahend meets only
  // the first cube, in [0.5,1]^2 x [0,0.5] (1/8), and touches the second in the plane z = 0.5.
  auto data = GeometryCache::data(part.Object, scene);
  EXPECT_NEAR(volumeOf(data), 1.875 - 0.125, 1e-12);
  GeometryCache cache;
  auto surface = cache.object(part.Object, scene);
  EXPECT_GT(surface->GetNumberOfPolys(), 0);

  // Saved as the tree (not a file) and read back equal.
  const std::string saved = SceneFile::serialize(scene, dir);
  EXPECT_NE(saved.find("\"csg\""), std::string::npos);
  EXPECT_NE(saved.find("\"teapot\""), std::string::npos);
  Scene again = SceneFile::parse(saved, "again.parallax.json", dir);
  EXPECT_EQ(again.at(again.roots()[0]).Object, part.Object);
  EXPECT_EQ(again.at(again.roots()[1]).Object, scene.at(scene.roots()[1]).Object);
  EXPECT_NEAR(volumeOf(GeometryCache::data(again.at(again.roots()[0]).Object, again)), 1.75, 1e-12);
}

TEST_F(ModelingRegistry, CsgFileLeavesAreRewrittenWhenTheSceneIsSavedElsewhere)
{
  namespace fs = std::filesystem;
  const std::string text = R"({
    "format": "parallax-scene", "version": 1,
    "nodes": [{"name": "part", "object": {"csg": {"op": "union", "children": [
      {"file": "cube_a.off"},
      {"op": "intersection", "children": [
        {"file": "cube_a.off", "transform": {"translate": [0.5, 0, 0]}},
        {"file": "/nonexistent/abs.off"}]}]}}}]})";
  const fs::path data = fs::path(PARALLAX_TEST_DATA_DIR) / "Modeling";
  Scene scene = SceneFile::parse(text, "csg.parallax.json", data.string());
  const fs::path out = fs::path(PARALLAX_TEST_OUTPUT_DIR) / "modeling-rebase" / "deeper";
  fs::create_directories(out);
  const fs::path saved = out / "moved.parallax.json";
  SceneFile::save(scene, saved.string());

  // Every relative leaf now names cube_a.off relative to the new folder; the absolute one is
  // kept as written.
  std::ifstream in(saved);
  std::stringstream written;
  written << in.rdbuf();
  const std::string expected =
    (data / "cube_a.off").lexically_normal().lexically_relative(fs::absolute(out)).generic_string();
  ASSERT_FALSE(expected.empty());
  std::size_t hits = 0;
  for (std::size_t at = written.str().find("\"" + expected + "\""); at != std::string::npos;
       at = written.str().find("\"" + expected + "\"", at + 1))
  {
    ++hits;
  }
  EXPECT_EQ(hits, 2u) << written.str();
  EXPECT_NE(written.str().find("\"/nonexistent/abs.off\""), std::string::npos) << written.str();
  EXPECT_EQ(written.str().find("\"cube_a.off\""), std::string::npos) << written.str();

  // Loaded from the new place, the tree names the same files as before.
  Scene again = SceneFile::load(saved.string());
  const auto before =
    CsgTree::fromJson(scene.at(scene.roots()[0]).Object.Description, "before", data.string())
      .files();
  const auto after =
    CsgTree::fromJson(again.at(again.roots()[0]).Object.Description, "after", again.BaseDir)
      .files();
  ASSERT_EQ(after.size(), before.size());
  for (std::size_t i = 0; i < before.size(); ++i)
  {
    EXPECT_EQ(fs::weakly_canonical(after[i]), fs::weakly_canonical(before[i]));
  }

  // Rebasing is the identity for the same folder and leaves non-JSON text alone.
  EXPECT_EQ(CsgTree::rebaseFiles(R"({"file":"a/b.stl"})", "/x/y", "/x/y"), R"({"file":"a/b.stl"})");
  EXPECT_EQ(
    CsgTree::rebaseFiles(R"({"file":"b.stl"})", "/x/y", "/x/z/w"), R"({"file":"../../y/b.stl"})");
  EXPECT_EQ(CsgTree::rebaseFiles("not json", "/x", "/y"), "not json");
}

TEST_F(ModelingRegistry, CsgSceneErrorsNameTheFileAndThePath)
{
  auto expectError = [](const std::string& csg, const std::string& fragment)
  {
    const std::string text =
      R"({"format": "parallax-scene", "version": 1, "nodes": [{"name": "x", "object": {"csg": )" +
      csg + "}}]}";
    try
    {
      SceneFile::parse(text, "bad.parallax.json", "");
      ADD_FAILURE() << "accepted: " << csg;
    }
    catch (const Error& e)
    {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("bad.parallax.json: at /nodes/0/object/csg", 0), 0u) << what;
      EXPECT_NE(what.find(fragment), std::string::npos) << what;
    }
  };
  expectError(R"({"op": "union", "children": [{"primitive": "box"}]})", "exactly two children");
  expectError(R"({"source": "nonesuch"})", "unknown source 'nonesuch'");
  expectError(R"({"primitive": "sphere", "radius": -1})", "positive");
  // A file leaf that does not exist fails when evaluated, naming the file.
  Scene scene = SceneFile::parse(
    R"({"format": "parallax-scene", "version": 1, "nodes": [{"name": "x", "object":
      {"csg": {"op": "union", "children": [{"file": "missing.stl"}, {"primitive": "box"}]}}}]})",
    "s.parallax.json",
    "/tmp");
  try
  {
    GeometryCache::data(scene.at(scene.roots()[0]).Object, scene);
    FAIL() << "a missing file was accepted";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("/tmp/missing.stl"), std::string::npos) << e.what();
  }
}

TEST_F(ModelingRegistry, ValidatedInputCacheAnswersOnlyForIdenticalMeshes)
{
  clearBooleanInputCache();
  auto a = unitCube();
  const double c[3] = { 1, 1, 1 };
  const double s[3] = { 1, 1, 1 };
  auto b = makeCsgBox(c, s); // [0.5, 1.5]^3
  const BooleanResult first = booleanOperation(a, b, BooleanOperation::Union);
  EXPECT_EQ(first.CachedInputs, 0);
  EXPECT_NEAR(first.Volume, 1.875, 1e-12);
  const BooleanResult second = booleanOperation(a, b, BooleanOperation::Intersection);
  EXPECT_EQ(second.CachedInputs, 2);
  EXPECT_NEAR(second.Volume, 0.125, 1e-12);
  // The same object with moved points is new content: converted and checked again.
  for (vtkIdType i = 0; i < b->GetNumberOfPoints(); ++i)
  {
    double p[3];
    b->GetPoint(i, p);
    p[0] += 0.25;
    b->GetPoints()->SetPoint(i, p);
  }
  b->Modified();
  const BooleanResult third = booleanOperation(a, b, BooleanOperation::Intersection);
  EXPECT_EQ(third.CachedInputs, 1);
  EXPECT_NEAR(third.Volume, 0.25 * 0.5 * 0.5, 1e-12);
  // Without the cache nothing is reused.
  BooleanOptions off;
  off.CacheInputs = false;
  EXPECT_EQ(booleanOperation(a, b, BooleanOperation::Intersection, off).CachedInputs, 0);
}
