// SPDX-License-Identifier: GPL-3.0-or-later
// Offscreen (OSMesa) renders compared with PNG baselines in tests/baselines.
#include "pxError.h"
#include "pxHeadlessRenderer.h"
#include "pxImageComparison.h"
#include "pxScene.h"
#include "pxSceneFile.h"
#include "pxSoftwareImageComparison.h"
#include "pxSoftwareRenderer.h"

#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <set>

using namespace parallax;

namespace
{
RenderOptions size(int w, int h)
{
  RenderOptions o;
  o.Width = w;
  o.Height = h;
  return o;
}

std::size_t distinctColours(vtkImageData* image)
{
  auto* px = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  std::set<unsigned> colours;
  for (vtkIdType i = 0; i < px->GetNumberOfTuples(); ++i)
  {
    colours.insert((unsigned(px->GetValue(3 * i)) << 16) |
                   (unsigned(px->GetValue(3 * i + 1)) << 8) | px->GetValue(3 * i + 2));
  }
  return colours.size();
}

Scene representations()
{
  Scene s;
  s.Name = "representations";
  s.Back.Gradient = false;
  s.Back.Bottom = s.Back.Top = { 1, 1, 1 };
  const std::pair<Representation, double> looks[] = { { Representation::Points, -1.5 },
    { Representation::Wireframe, -0.5 },
    { Representation::Surface, 0.5 },
    { Representation::SurfaceWithEdges, 1.5 } };
  for (const auto& [style, x] : looks)
  {
    Node n;
    n.Name = representationName(style);
    n.Object.Type = ObjectSpec::Kind::Source;
    n.Object.Source = "sphere";
    n.Object.Params["radius"] = { 0.45 };
    n.Object.Params["theta_resolution"] = { 16 };
    n.Object.Params["phi_resolution"] = { 8 };
    n.Xform.Translate = { x, 0, 0 };
    n.Look.Color = { 0.2, 0.4, 0.8 };
    n.Look.Style = style;
    s.add(n);
  }
  CameraSpec cam;
  cam.Position = { 0, 0, 3.4 };
  s.Camera = cam;
  return s;
}
} // namespace

// One renderer (one OSMesa context) per test, destroyed with the test: a static one would be
// destroyed after Mesa's own exit handlers have torn llvmpipe down, and crash.
class Render : public ::testing::Test
{
protected:
  HeadlessRenderer R;
};

TEST_F(Render, DemoSceneMatchesBaseline)
{
  auto image = R.render(SceneFile::load(PARALLAX_DEMO_SCENE), size(640, 360));
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 640);
  EXPECT_EQ(dims[1], 360);
  EXPECT_GT(distinctColours(image), 500u) << "the demo render looks blank";
  const auto cmp = ImageComparison::compare(image, "demo_640x360");
  EXPECT_TRUE(cmp.Passed) << cmp.Message;
}

TEST_F(Render, RepresentationsMatchBaseline)
{
  auto image = R.render(representations(), size(400, 120));
  const auto cmp = ImageComparison::compare(image, "representations_400x120");
  EXPECT_TRUE(cmp.Passed) << cmp.Message;
}

TEST_F(Render, DataFileWithCameraPresetMatchesBaseline)
{
  RenderOptions o = size(320, 240);
  o.Preset = CameraPreset::Front;
  auto image =
    R.render(Scene::fromDataFile(std::string(PARALLAX_TEST_DATA_DIR) + "/owl_decimated.vtp"), o);
  const auto cmp = ImageComparison::compare(image, "owl_front_320x240");
  EXPECT_TRUE(cmp.Passed) << cmp.Message;
}

TEST_F(Render, ComparisonDetectsAChange)
{
  // The comparison must be able to fail: a different colour is far over the threshold.
  Scene s = representations();
  auto a = R.render(s, size(400, 120));
  for (NodeId id : s.depthFirst())
  {
    s.at(id).Look.Color = { 0.9, 0.2, 0.1 };
  }
  auto b = R.render(s, size(400, 120));
  EXPECT_GT(ImageComparison::difference(a, b), ImageComparison::Threshold);
  // And rendering is deterministic: the same scene twice gives the same pixels.
  auto c = R.render(representations(), size(400, 120));
  EXPECT_EQ(ImageComparison::difference(a, c), 0.0);
}

TEST_F(Render, MissingObjectFailsInStrictModeOnly)
{
  Scene s = representations();
  Node broken;
  broken.Name = "broken";
  broken.Object.Type = ObjectSpec::Kind::File;
  broken.Object.File = "/no/such/mesh.ply";
  s.add(broken);
  EXPECT_THROW(R.render(s, size(64, 64)), Error);
  RenderOptions lenient = size(64, 64);
  lenient.Strict = false;
  EXPECT_NO_THROW(R.render(s, lenient));
}

TEST_F(Render, SoftwarePipelineAgreesWithOpenGLAwayFromEdges)
{
  // The lecture's software pipeline is the rendering oracle: on the demo scene, with the
  // same camera and lights, fewer than 1 % of the pixels away from object edges (1 px) may
  // differ by more than 16/255 in any channel (modules/SoftwareRender/README.md).
  const Scene demo = SceneFile::load(PARALLAX_DEMO_SCENE);
  auto gl = R.render(demo, size(320, 180));
  SoftwareRenderer software;
  SoftwareOptions options;
  options.TriangleIds = true;
  const SoftwareFrame frame = software.render(demo, software.camera(demo, 320, 180), options);
  const auto cmp = SoftwareImageComparison::compare(
    frame.Image, gl, SoftwareImageComparison::objectIds(frame), 16, 1);
  EXPECT_LT(cmp.Fraction, 0.01) << cmp.Differing << " of " << cmp.Compared << " pixels differ";
  EXPECT_GT(cmp.Compared, 320u * 180u / 2);
}

TEST_F(Render, GpuShadingModelsAgreeWithTheSoftwarePipeline)
{
  // True Gouraud, hybrid and flat on the GPU (shader replacements) against the software
  // pipeline's implementation of the same models, with the same camera and lights.
  const Scene demo = SceneFile::load(PARALLAX_DEMO_SCENE);
  SoftwareRenderer software;
  RenderOptions o = size(320, 180);
  std::map<std::string, vtkSmartPointer<vtkImageData>> gpu;
  for (ShadingModel model :
    { ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong, ShadingModel::Hybrid })
  {
    o.Shading = shadingModelName(model);
    gpu[o.Shading] = R.render(demo, o);
    SoftwareOptions options;
    options.TriangleIds = true;
    options.Shading = model;
    const SoftwareFrame frame = software.render(demo, software.camera(demo, 320, 180), options);
    const auto cmp = SoftwareImageComparison::compare(
      frame.Image, gpu[o.Shading], SoftwareImageComparison::objectIds(frame), 16, 1);
    EXPECT_LT(cmp.Fraction, 0.01) << o.Shading << ": " << cmp.Differing << " of " << cmp.Compared
                                  << " pixels differ";
    // Each model's GPU image against its OSMesa baseline.
    const auto baseline = ImageComparison::compare(gpu[o.Shading], "shading_demo_" + o.Shading);
    EXPECT_TRUE(baseline.Passed) << baseline.Message;
  }
  // Phong is VTK's own path: the same image as without a shading option.
  const auto plain = R.render(demo, size(320, 180));
  EXPECT_LT(ImageComparison::difference(plain, gpu["phong"]), 1e-9);
  // Gouraud misses highlights inside polygons: it differs from Phong; the hybrid is closer.
  auto meanAbsolute = [](vtkImageData* a, vtkImageData* b)
  {
    auto* pa = static_cast<unsigned char*>(a->GetScalarPointer());
    auto* pb = static_cast<unsigned char*>(b->GetScalarPointer());
    const vtkIdType n = a->GetNumberOfPoints() * a->GetNumberOfScalarComponents();
    double sum = 0.0;
    for (vtkIdType i = 0; i < n; ++i)
    {
      sum += std::abs(static_cast<int>(pa[i]) - static_cast<int>(pb[i]));
    }
    return sum / static_cast<double>(n);
  };
  EXPECT_GT(meanAbsolute(gpu["gouraud"], gpu["phong"]), 0.01) << "Gouraud looks like Phong";

  // A coarse shiny sphere: the highlight falls inside polygons, Gouraud loses it, the hybrid
  // (Phong at every second pixel) keeps it.
  Scene ball;
  Node n;
  n.Name = "ball";
  n.Object.Type = ObjectSpec::Kind::Source;
  n.Object.Source = "sphere";
  n.Object.Params = { { "theta_resolution", { 10 } }, { "phi_resolution", { 6 } } };
  n.Look.Specular = 1.0;
  ball.add(n);
  RenderOptions b = size(200, 200);
  b.Preset = CameraPreset::Front;
  std::map<std::string, vtkSmartPointer<vtkImageData>> shiny;
  for (const char* model : { "gouraud", "phong", "hybrid" })
  {
    b.Shading = model;
    shiny[model] = R.render(ball, b);
    const auto baseline =
      ImageComparison::compare(shiny[model], std::string("shading_coarse_sphere_") + model);
    EXPECT_TRUE(baseline.Passed) << baseline.Message;
  }
  const double gouraud = meanAbsolute(shiny["gouraud"], shiny["phong"]);
  const double hybrid = meanAbsolute(shiny["hybrid"], shiny["phong"]);
  EXPECT_GT(gouraud, 1.0) << "Gouraud should lose the highlight of a coarse sphere";
  EXPECT_LT(hybrid, 0.5 * gouraud) << "the hybrid should be much closer to Phong";
}
