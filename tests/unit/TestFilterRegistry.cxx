// SPDX-License-Identifier: GPL-3.0-or-later
// The filter registry: built-in filters against VTK used directly, the declared properties
// (validation, defaults, --set parsing) and filter nodes in scene files.
#include "pxError.h"
#include "pxFilterRegistry.h"
#include "pxGeometryCache.h"
#include "pxScene.h"
#include "pxSceneFile.h"

#include <gtest/gtest.h>

#include <vtkAlgorithmOutput.h>
#include <vtkAppendFilter.h>
#include <vtkArrowSource.h>
#include <vtkContourFilter.h>
#include <vtkCutter.h>
#include <vtkDataSet.h>
#include <vtkDataSetSurfaceFilter.h>
#include <vtkElevationFilter.h>
#include <vtkGlyph3D.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkOutlineFilter.h>
#include <vtkPlane.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkQuadricDecimation.h>
#include <vtkRTAnalyticSource.h>
#include <vtkShrinkFilter.h>
#include <vtkSphereSource.h>
#include <vtkTableBasedClipDataSet.h>
#include <vtkThreshold.h>
#include <vtkTriangleFilter.h>
#include <vtkUnstructuredGrid.h>
#include <vtkWindowedSincPolyDataFilter.h>
#include <vtkXMLPolyDataWriter.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace parallax;
namespace fs = std::filesystem;

namespace
{
vtkSmartPointer<vtkPolyData> sphere(double radius = 0.5, int resolution = 48)
{
  vtkNew<vtkSphereSource> s;
  s->SetRadius(radius);
  s->SetThetaResolution(resolution);
  s->SetPhiResolution(resolution);
  s->Update();
  return s->GetOutput();
}

FilterParameters numbers(std::map<std::string, std::vector<double>> n)
{
  FilterParameters p;
  p.Numbers = std::move(n);
  return p;
}

/** Keeps every filter result alive for the test's duration (SafeDownCast gives raw pointers). */
std::vector<vtkSmartPointer<vtkDataObject>>& results()
{
  static std::vector<vtkSmartPointer<vtkDataObject>> kept;
  return kept;
}

vtkDataObject* run(const std::string& filter, const FilterParameters& p, vtkDataObject* input)
{
  results().push_back(FilterRegistry::instance().apply(filter, p, input));
  return results().back();
}

std::string problem(const std::string& filter, const FilterParameters& p)
{
  return FilterRegistry::instance().validate(filter, p);
}
} // namespace

TEST(FilterRegistry, BuiltinsAreDeclared)
{
  const FilterRegistry& r = FilterRegistry::instance();
  for (const char* name : { "clip",
         "slice",
         "threshold",
         "contour",
         "decimate",
         "smooth",
         "normals",
         "outline",
         "extract_surface",
         "shrink",
         "elevation",
         "glyph" })
  {
    const FilterEntry* e = r.find(name);
    ASSERT_NE(e, nullptr) << name;
    EXPECT_FALSE(e->Label.empty()) << name;
    EXPECT_FALSE(e->Help.empty()) << name;
    for (const auto& p : e->Properties)
    {
      EXPECT_FALSE(p.Label.empty()) << name << "." << p.Name;
      // Every default must itself be valid.
      EXPECT_EQ(r.validate(name, r.complete(name, {})), "") << name << "." << p.Name;
    }
  }
}

TEST(FilterRegistry, ClipEqualsVtkDirectly)
{
  auto input = sphere();
  FilterParameters p = numbers({ { "origin", { 0.1, 0, 0 } }, { "normal", { 1, 0, 0 } } });
  auto out = vtkDataSet::SafeDownCast(run("clip", p, input));
  ASSERT_NE(out, nullptr);

  vtkNew<vtkPlane> plane;
  plane->SetOrigin(0.1, 0, 0);
  plane->SetNormal(1, 0, 0);
  vtkNew<vtkTableBasedClipDataSet> direct;
  direct->SetInputData(input);
  direct->SetClipFunction(plane);
  direct->Update();
  EXPECT_EQ(out->GetNumberOfCells(), direct->GetOutput()->GetNumberOfCells());
  EXPECT_EQ(out->GetNumberOfPoints(), direct->GetOutput()->GetNumberOfPoints());
  EXPECT_GT(out->GetNumberOfCells(), 0);
  EXPECT_LT(out->GetNumberOfCells(), input->GetNumberOfCells());
  double b[6];
  out->GetBounds(b);
  EXPECT_GE(b[0], 0.1 - 1e-6); // kept side only
  EXPECT_NEAR(b[1], 0.5, 1e-3);

  p.Numbers["invert"] = { 1 };
  auto other = vtkDataSet::SafeDownCast(run("clip", p, input));
  other->GetBounds(b);
  EXPECT_LE(b[1], 0.1 + 1e-6);
}

namespace
{
/** The output of a VTK algorithm run directly on input (port 0 for data, port 1 optional). */
vtkSmartPointer<vtkDataSet> direct(vtkAlgorithm* algorithm, vtkDataObject* input)
{
  algorithm->SetInputDataObject(0, input);
  algorithm->Update();
  results().push_back(algorithm->GetOutputDataObject(0));
  return vtkDataSet::SafeDownCast(results().back());
}

/** Same points (in order, exactly) and the same number of cells. */
void expectSameData(vtkDataSet* a, vtkDataSet* b, const std::string& what)
{
  ASSERT_NE(a, nullptr) << what;
  ASSERT_NE(b, nullptr) << what;
  EXPECT_GT(a->GetNumberOfPoints(), 0) << what;
  ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints()) << what;
  EXPECT_EQ(a->GetNumberOfCells(), b->GetNumberOfCells()) << what;
  double worst = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    for (int k = 0; k < 3; ++k)
    {
      worst = std::max(worst, std::abs(p[k] - q[k]));
    }
  }
  EXPECT_EQ(worst, 0.0) << what;
}
} // namespace

// The issue's "filters equal VTK's direct use on the same input": each built-in filter with
// non-default parameters against the VTK class it wraps, set up by hand.
TEST(FilterRegistry, EveryBuiltinEqualsVtkDirectUse)
{
  auto ball = sphere(0.5, 32);
  {
    vtkNew<vtkTriangleFilter> triangles;
    vtkNew<vtkQuadricDecimation> d;
    triangles->SetInputData(ball);
    d->SetInputConnection(triangles->GetOutputPort());
    d->SetTargetReduction(0.6);
    d->VolumePreservationOn();
    d->Update();
    expectSameData(
      vtkDataSet::SafeDownCast(run("decimate", numbers({ { "reduction", { 0.6 } } }), ball)),
      d->GetOutput(),
      "decimate");
  }
  {
    vtkNew<vtkWindowedSincPolyDataFilter> f;
    f->SetNumberOfIterations(7);
    f->SetPassBand(0.05);
    f->NormalizeCoordinatesOn();
    expectSameData(
      vtkDataSet::SafeDownCast(
        run("smooth", numbers({ { "iterations", { 7 } }, { "passband", { 0.05 } } }), ball)),
      direct(f, ball),
      "smooth");
  }
  {
    vtkNew<vtkPolyDataNormals> f;
    f->SetFeatureAngle(10);
    f->SetSplitting(true);
    vtkDataSet* ours = vtkDataSet::SafeDownCast(
      run("normals", numbers({ { "feature_angle", { 10 } }, { "splitting", { 1 } } }), ball));
    vtkDataSet* theirs = direct(f, ball);
    expectSameData(ours, theirs, "normals");
    ASSERT_NE(ours->GetPointData()->GetNormals(), nullptr);
  }
  {
    vtkNew<vtkOutlineFilter> f;
    expectSameData(vtkDataSet::SafeDownCast(run("outline", {}, ball)), direct(f, ball), "outline");
  }
  {
    vtkNew<vtkShrinkFilter> f;
    f->SetShrinkFactor(0.3);
    expectSameData(
      vtkDataSet::SafeDownCast(run("shrink", numbers({ { "factor", { 0.3 } } }), ball)),
      direct(f, ball),
      "shrink");
  }
  {
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(0, 0.1, 0);
    plane->SetNormal(0, 1, 1);
    vtkNew<vtkCutter> f;
    f->SetCutFunction(plane);
    expectSameData(
      vtkDataSet::SafeDownCast(
        run("slice", numbers({ { "origin", { 0, 0.1, 0 } }, { "normal", { 0, 1, 1 } } }), ball)),
      direct(f, ball),
      "slice");
  }
  vtkNew<vtkElevationFilter> elevation;
  elevation->SetLowPoint(0, 0, -0.5);
  elevation->SetHighPoint(0, 0, 0.5);
  vtkSmartPointer<vtkDataSet> elevated = direct(elevation, ball);
  {
    vtkDataSet* ours = vtkDataSet::SafeDownCast(
      run("elevation", numbers({ { "low", { 0, 0, -0.5 } }, { "high", { 0, 0, 0.5 } } }), ball));
    expectSameData(ours, elevated, "elevation");
  }
  {
    vtkNew<vtkThreshold> f;
    f->SetLowerThreshold(0.2);
    f->SetUpperThreshold(0.7);
    f->SetThresholdFunction(vtkThreshold::THRESHOLD_BETWEEN);
    f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Elevation");
    FilterParameters t = numbers({ { "lower", { 0.2 } }, { "upper", { 0.7 } } });
    t.Strings["method"] = "between";
    t.Strings["array"] = "point:Elevation";
    expectSameData(
      vtkDataSet::SafeDownCast(run("threshold", t, elevated)), direct(f, elevated), "threshold");
  }
  {
    vtkNew<vtkAppendFilter> grid; // an unstructured grid, so the surface filter has work to do
    grid->SetInputData(ball);
    grid->Update();
    vtkNew<vtkDataSetSurfaceFilter> f;
    expectSameData(vtkDataSet::SafeDownCast(run("extract_surface", {}, grid->GetOutput())),
      direct(f, grid->GetOutput()),
      "extract_surface");
  }
  {
    vtkNew<vtkRTAnalyticSource> wavelet;
    wavelet->SetWholeExtent(-8, 8, -8, 8, -8, 8);
    wavelet->Update();
    vtkNew<vtkContourFilter> f;
    f->SetValue(0, 150.0);
    f->SetComputeNormals(false);
    FilterParameters c = numbers({ { "value", { 150.0 } }, { "normals", { 0 } } });
    expectSameData(vtkDataSet::SafeDownCast(run("contour", c, wavelet->GetOutput())),
      direct(f, wavelet->GetOutput()),
      "contour");
  }
  {
    vtkNew<vtkPolyDataNormals> withNormals; // point normals as the vectors to glyph
    withNormals->SetSplitting(false);
    vtkSmartPointer<vtkDataSet> oriented = direct(withNormals, ball);
    vtkNew<vtkArrowSource> arrow;
    vtkNew<vtkGlyph3D> f;
    f->SetSourceConnection(arrow->GetOutputPort());
    f->SetScaleFactor(0.25);
    f->SetVectorModeToUseVector();
    f->SetScaleModeToScaleByVector();
    f->OrientOn();
    f->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Normals");
    FilterParameters g = numbers({ { "scale", { 0.25 } } });
    g.Strings["array"] = "Normals";
    expectSameData(
      vtkDataSet::SafeDownCast(run("glyph", g, oriented)), direct(f, oriented), "glyph");
  }
}

TEST(FilterRegistry, SliceOfSphereIsACircle)
{
  const double r = 0.5;
  auto out = vtkPolyData::SafeDownCast(
    run("slice", numbers({ { "origin", { 0, 0, 0.3 } } }), sphere(r, 96)));
  ASSERT_NE(out, nullptr);
  ASSERT_GT(out->GetNumberOfPoints(), 50);
  // The cut of a sphere of radius r at height h is a circle of radius sqrt(r^2 - h^2); the
  // tessellated sphere lies inside the true one, so the points are within a small tolerance.
  const double expected = std::sqrt(r * r - 0.3 * 0.3);
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double x[3];
    out->GetPoint(i, x);
    EXPECT_NEAR(x[2], 0.3, 1e-6);
    EXPECT_NEAR(std::hypot(x[0], x[1]), expected, 2e-3);
  }
}

TEST(FilterRegistry, ContourOfDistanceFieldIsASphere)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(41, 41, 41);
  image->SetOrigin(-1, -1, -1);
  image->SetSpacing(0.05, 0.05, 0.05);
  image->AllocateScalars(VTK_DOUBLE, 1);
  for (int k = 0; k < 41; ++k)
  {
    for (int j = 0; j < 41; ++j)
    {
      for (int i = 0; i < 41; ++i)
      {
        const double x = -1 + 0.05 * i, y = -1 + 0.05 * j, z = -1 + 0.05 * k;
        *static_cast<double*>(image->GetScalarPointer(i, j, k)) = std::sqrt(x * x + y * y + z * z);
      }
    }
  }
  FilterParameters p;
  p.Numbers["value"] = { 0.7 };
  auto out = vtkPolyData::SafeDownCast(run("contour", p, image));
  ASSERT_NE(out, nullptr);
  ASSERT_GT(out->GetNumberOfPolys(), 100);
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); i += 7)
  {
    double x[3];
    out->GetPoint(i, x);
    // Linear interpolation of a distance field between grid points: error below h^2/(2r).
    EXPECT_NEAR(std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]), 0.7, 0.05 * 0.05 / 1.4 + 1e-6);
  }
  EXPECT_NE(out->GetPointData()->GetNormals(), nullptr);
}

TEST(FilterRegistry, DecimateAndThreshold)
{
  auto input = sphere(0.5, 64);
  auto out =
    vtkPolyData::SafeDownCast(run("decimate", numbers({ { "reduction", { 0.75 } } }), input));
  ASSERT_NE(out, nullptr);
  const double kept =
    static_cast<double>(out->GetNumberOfPolys()) / static_cast<double>(input->GetNumberOfPolys());
  EXPECT_NEAR(kept, 0.25, 0.03);

  // Elevation along z gives scalars z + 0.5 in [0, 1]; keep the cells whose points are all
  // >= 0.5 (the upper half).
  auto elevated =
    run("elevation", numbers({ { "low", { 0, 0, -0.5 } }, { "high", { 0, 0, 0.5 } } }), input);
  FilterParameters t = numbers({ { "upper", { 0.5 } } });
  t.Strings["method"] = "above";
  auto upper = vtkDataSet::SafeDownCast(run("threshold", t, elevated));
  ASSERT_NE(upper, nullptr);
  ASSERT_GT(upper->GetNumberOfCells(), 0);
  double b[6];
  upper->GetBounds(b);
  EXPECT_GE(b[4], -1e-6);
  EXPECT_NEAR(b[5], 0.5, 1e-6);
}

TEST(FilterRegistry, ValidationNamesTheProblem)
{
  EXPECT_NE(problem("nope", {}).find("unknown filter 'nope'"), std::string::npos);
  EXPECT_NE(problem("clip", numbers({ { "size", { 1 } } })).find("has no property 'size'"),
    std::string::npos);
  EXPECT_NE(problem("decimate", numbers({ { "reduction", { 1.5 } } })).find("must lie in"),
    std::string::npos);
  EXPECT_NE(problem("clip", numbers({ { "normal", { 1, 0 } } })).find("takes 3 numbers"),
    std::string::npos);
  EXPECT_NE(
    problem("clip", numbers({ { "normal", { 0, 0, 0 } } })).find("zero vector"), std::string::npos);
  EXPECT_NE(problem("smooth", numbers({ { "iterations", { 2.5 } } })).find("whole number"),
    std::string::npos);
  FilterParameters bad;
  bad.Strings["method"] = "sideways";
  EXPECT_NE(problem("threshold", bad).find("'sideways' is not one of"), std::string::npos);
  EXPECT_THROW(
    FilterRegistry::instance().apply("decimate", numbers({ { "reduction", { 2 } } }), sphere()),
    Error);
}

TEST(FilterRegistry, ParseAssignment)
{
  const FilterRegistry& r = FilterRegistry::instance();
  FilterParameters p;
  r.parseAssignment("clip", "normal=0,1,0", p);
  r.parseAssignment("clip", "invert=on", p);
  r.parseAssignment("threshold", "array=cell:Pressure", p);
  EXPECT_EQ(p.numbers("normal"), (std::vector<double>{ 0, 1, 0 }));
  EXPECT_EQ(p.number("invert"), 1.0);
  EXPECT_EQ(p.string("array"), "cell:Pressure");
  EXPECT_THROW(r.parseAssignment("clip", "normal=0,x,0", p), Error);
  EXPECT_THROW(r.parseAssignment("clip", "invert=maybe", p), Error);
  EXPECT_THROW(r.parseAssignment("clip", "color=1", p), Error);
  EXPECT_THROW(r.parseAssignment("clip", "=1", p), Error);
}

TEST(FilterRegistry, FilterNodesInSceneFiles)
{
  const fs::path dir = fs::path(PARALLAX_TEST_OUTPUT_DIR) / "filter-scene";
  fs::create_directories(dir / "data");
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(sphere(1.0, 32));
  writer->SetFileName((dir / "data" / "ball.vtp").string().c_str());
  ASSERT_EQ(writer->Write(), 1);
  const std::string text = R"({ "format": "parallax-scene", "version": 1, "nodes": [
    { "name": "Half", "object": { "filter": "clip",
        "params": { "normal": [0, 0, 1], "invert": true },
        "input": { "filter": "shrink", "params": { "factor": 0.5 },
                   "input": { "file": "data/ball.vtp" } } } } ] })";
  const Scene scene = SceneFile::parse(text, (dir / "a.parallax.json").string(), dir.string());
  const Node& n = scene.at(scene.children(NoNode).front());
  ASSERT_EQ(n.Object.Type, ObjectSpec::Kind::Filter);
  EXPECT_EQ(n.Object.describe(), "clip(shrink(data/ball.vtp))");
  GeometryCache cache;
  auto surface = cache.object(n.Object, scene);
  ASSERT_NE(surface, nullptr);
  double b[6];
  surface->GetBounds(b);
  EXPECT_LE(b[5], 1e-6); // inverted clip along +z keeps z <= 0
  EXPECT_LT(b[4], -0.5);

  // Written from another folder, the nested file stays findable; the round trip is exact.
  const fs::path other = dir / "elsewhere";
  fs::create_directories(other);
  const std::string saved = SceneFile::serialize(scene, other.string());
  EXPECT_NE(saved.find("../data/ball.vtp"), std::string::npos) << saved;
  const Scene again = SceneFile::parse(saved, (other / "b.parallax.json").string(), other.string());
  const Node& m = again.at(again.children(NoNode).front());
  EXPECT_EQ(m.Object.Filter, "clip");
  EXPECT_EQ(m.Object.FilterParams, n.Object.FilterParams);
  EXPECT_EQ(again.resolvePath(m.Object.Inputs[0].Inputs[0].File),
    scene.resolvePath(n.Object.Inputs[0].Inputs[0].File));

  // Errors carry the JSON pointer of the offending part.
  auto errorOf = [&](const std::string& object)
  {
    try
    {
      SceneFile::parse(std::string(R"({ "format": "parallax-scene", "version": 1, "nodes": [
        { "name": "X", "object": )") +
                         object + "}]}",
        "bad.parallax.json",
        dir.string());
    }
    catch (const Error& e)
    {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(errorOf(R"({"filter": "clip"})").find("needs an \"input\""), std::string::npos);
  EXPECT_NE(errorOf(R"({"filter": "warp", "input": {"source": "sphere"}})")
              .find("/nodes/0/object/filter: unknown filter 'warp'"),
    std::string::npos);
  EXPECT_NE(
    errorOf(R"({"filter": "shrink", "params": {"factor": 3}, "input": {"source": "sphere"}})")
      .find("/nodes/0/object/params"),
    std::string::npos);
  EXPECT_NE(errorOf(R"({"filter": "shrink", "input": {"source": "pyramid"}})")
              .find("/nodes/0/object/input/source"),
    std::string::npos);
}
