// SPDX-License-Identifier: GPL-3.0-or-later
// The scene's shading section (ka, kd, ks, n, R.V / N.H, lights at infinity and point lights,
// clipping planes) on the GPU path (shader replacements, vtkProperty, vtkLight, mapper
// clipping planes) against the software pipeline, which reads the same section.
#include "pxGeometryCache.h"
#include "pxOffscreenWindow.h"
#include "pxScene.h"
#include "pxSceneRenderer.h"
#include "pxSceneShading.h"
#include "pxShadingSettings.h"
#include "pxSoftwareImageComparison.h"
#include "pxSoftwareRenderer.h"

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkWindowToImageFilter.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

using namespace parallax;

namespace
{
constexpr int W = 240;
constexpr int H = 180;

Scene shinyScene(const std::string& specular)
{
  Scene s;
  s.Name = "materials";
  s.Back.Gradient = false;
  s.Back.Bottom = s.Back.Top = { 0, 0, 0 };
  Node ball;
  ball.Name = "ball";
  ball.Object.Type = ObjectSpec::Kind::Source;
  ball.Object.Source = "sphere";
  ball.Object.Params = { { "theta_resolution", { 64 } }, { "phi_resolution", { 32 } } };
  ball.Look.Color = { 0.8, 0.3, 0.2 };
  s.add(ball);
  CameraSpec cam;
  cam.Position = { 0, 0, 3 };
  s.Camera = cam;
  ShadingSettings settings = ShadingSettings::fromJson(R"({
    "specular": ")" + specular + R"(",
    "lights": [ { "type": "directional", "direction": [0.3, 0.4, 1], "frame": "camera",
                  "color": [1, 0.95, 0.9], "intensity": 0.8 },
                { "type": "point", "position": [-1.5, -1, 2], "intensity": 0.5 } ],
    "objects": { "ball": { "material": { "ambient": 0.15, "diffuse": 0.6, "specular": 0.7,
                                         "specular_power": 25 } } } })",
    "test");
  settings.store(s);
  return s;
}

/** The GPU image of scene with its shading section, as the GUI and the CLI stage it. */
class GpuView
{
public:
  GpuView()
    : Window(W, H)
  {
  }

  vtkSmartPointer<vtkImageData> render(const Scene& scene, ShadingModel model)
  {
    vtkGenericOpenGLRenderWindow* window = this->Window.window();
    window->GetRenderers()->RemoveAllItems();
    vtkNew<vtkRenderer> renderer;
    window->AddRenderer(renderer);
    GeometryCache cache;
    SceneRenderer staged(renderer, cache);
    staged.build(scene);
    staged.applySettings(scene);
    applySceneShading(renderer, staged, scene, ShadingSettings::fromScene(scene), model);
    renderer->ResetCameraClippingRange();
    window->Render();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->ShouldRerenderOff();
    grab->Update();
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->DeepCopy(grab->GetOutput());
    window->RemoveRenderer(renderer);
    return image;
  }

private:
  OffscreenWindow Window;
};

SoftwareFrame software(const Scene& scene, ShadingModel model)
{
  SoftwareRenderer renderer;
  SoftwareOptions options;
  options.Shading = model;
  options.TriangleIds = true;
  // As the GPU view: no culling (a clipped object shows its inside).
  options.BackfaceCulling = false;
  ShadingSettings::fromScene(scene).applyTo(options);
  return renderer.render(scene, renderer.camera(scene, W, H), options);
}

double meanAbsolute(vtkImageData* a, vtkImageData* b)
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
}

/** Is the pixel (x, y) (y from the bottom) background black? */
bool background(vtkImageData* image, int x, int y)
{
  auto* p = static_cast<unsigned char*>(image->GetScalarPointer(x, y, 0));
  return p[0] == 0 && p[1] == 0 && p[2] == 0;
}
} // namespace

TEST(ShadingMaterials, GpuAgreesWithTheSoftwarePipelineForBothHighlightTerms)
{
  // Metric (as for the other agreement tests): pixels away from the software image's
  // object edges (1 px) that differ by more than 16/255 in a channel; fewer than 1 %.
  GpuView gpu;
  std::map<std::string, vtkSmartPointer<vtkImageData>> gl, sw;
  for (const char* specular : { "phong", "blinn" })
  {
    const Scene scene = shinyScene(specular);
    for (ShadingModel model :
      { ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong, ShadingModel::Hybrid })
    {
      const std::string key = std::string(specular) + "/" + shadingModelName(model);
      gl[key] = gpu.render(scene, model);
      const SoftwareFrame frame = software(scene, model);
      sw[key] = frame.Image;
      const auto cmp = SoftwareImageComparison::compare(
        frame.Image, gl[key], SoftwareImageComparison::objectIds(frame), 16, 1);
      EXPECT_LT(cmp.Fraction, 0.01)
        << key << ": " << cmp.Differing << " of " << cmp.Compared << " pixels differ";
      EXPECT_GT(cmp.Compared, 5000u) << key;
    }
  }
  // The two terms differ (N.H gives a wider highlight for the same n), on both paths alike.
  const double gpuDiff = meanAbsolute(gl["phong/phong"], gl["blinn/phong"]);
  const double swDiff = meanAbsolute(sw["phong/phong"], sw["blinn/phong"]);
  EXPECT_GT(gpuDiff, 0.5) << "R.V and N.H look the same on the GPU";
  EXPECT_GT(swDiff, 0.5) << "R.V and N.H look the same in software";
  EXPECT_NEAR(gpuDiff / swDiff, 1.0, 0.2);
}

TEST(ShadingMaterials, CoefficientsChangeTheImageAsTheModelSays)
{
  // kd = 0 and ks = 0 leave only the ambient term: every object pixel is ka * C.
  Scene scene = shinyScene("phong");
  ShadingSettings s = ShadingSettings::fromScene(scene);
  s.Objects["ball"].Look.Diffuse = 0.0;
  s.Objects["ball"].Look.Specular = 0.0;
  s.Objects["ball"].Look.Ambient = 0.5;
  s.store(scene);
  GpuView gpu;
  auto image = gpu.render(scene, ShadingModel::Phong);
  auto* centre = static_cast<unsigned char*>(image->GetScalarPointer(W / 2, H / 2, 0));
  EXPECT_NEAR(centre[0], 0.5 * 0.8 * 255, 1.5);
  EXPECT_NEAR(centre[1], 0.5 * 0.3 * 255, 1.5);
  EXPECT_NEAR(centre[2], 0.5 * 0.2 * 255, 1.5);
  const SoftwareFrame frame = software(scene, ShadingModel::Phong);
  auto* sc = static_cast<unsigned char*>(frame.Image->GetScalarPointer(W / 2, H / 2, 0));
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_NEAR(sc[c], centre[c], 1.0) << "channel " << c;
  }
}

TEST(ShadingMaterials, ClipPlaneCutsAtTheHandComputedColumn)
{
  // A unit square in z = 0 seen from (0, 0, 2) with a 30 degree view angle; the plane
  // x >= 0.25 (normal (1, 0, 0), d = -0.25) keeps the part right of x = 0.25. In z = 0, world
  // x maps to the window column W/2 + x / (2 tan 15 deg) * H/2 (distance 2; the vertical
  // angle fixes the scale): the cut is at column 120 + 0.25 / 0.53590 * 90 = 161.98, the
  // square's right edge (x = 0.5) at 203.97.
  Scene s;
  s.Back.Gradient = false;
  s.Back.Bottom = { 0, 0, 0 };
  Node quad;
  quad.Name = "quad";
  quad.Object.Type = ObjectSpec::Kind::Source;
  quad.Object.Source = "plane";
  quad.Look.Color = { 1, 1, 1 };
  s.add(quad);
  CameraSpec cam;
  cam.Position = { 0, 0, 2 };
  s.Camera = cam;
  ShadingSettings settings;
  settings.ClipPlanes.push_back(ClipPlane::parse("1,0,0,-0.25"));
  settings.store(s);
  const double scale = H / 2.0 / (2.0 * std::tan(15.0 * M_PI / 180.0));
  const double cut = W / 2.0 + 0.25 * scale;
  const double right = W / 2.0 + 0.5 * scale;
  ASSERT_NEAR(cut, 161.98, 0.01);
  ASSERT_NEAR(right, 203.97, 0.01);
  GpuView gpu;
  auto gl = gpu.render(s, ShadingModel::Phong);
  const SoftwareFrame frame = software(s, ShadingModel::Phong);
  for (vtkImageData* image : { gl.GetPointer(), frame.Image.GetPointer() })
  {
    const bool isGpu = image == gl.GetPointer();
    // Pixel centres x + 0.5 left of the cut are background, right of it (inside the
    // square) are lit.
    for (int x = 100; x < W; ++x)
    {
      const double c = x + 0.5; // the pixel centre
      const bool expectBackground = c < cut - 0.5 || c > right + 0.5;
      const bool expectObject = c > cut + 0.5 && c < right - 0.5;
      if (expectBackground)
      {
        EXPECT_TRUE(background(image, x, H / 2)) << (isGpu ? "gpu" : "software") << " x " << x;
      }
      if (expectObject)
      {
        EXPECT_FALSE(background(image, x, H / 2)) << (isGpu ? "gpu" : "software") << " x " << x;
      }
    }
  }
  // Flipped: the other part.
  settings.ClipPlanes[0] = settings.ClipPlanes[0].flipped();
  settings.store(s);
  auto flipped = gpu.render(s, ShadingModel::Phong);
  EXPECT_FALSE(background(flipped, 140, H / 2));
  EXPECT_TRUE(background(flipped, 180, H / 2));
  // Disabled: nothing is cut.
  settings.ClipPlanes[0].Enabled = false;
  settings.store(s);
  auto whole = gpu.render(s, ShadingModel::Phong);
  EXPECT_FALSE(background(whole, 140, H / 2));
  EXPECT_FALSE(background(whole, 180, H / 2));
}

TEST(ShadingMaterials, ClippedSphereAgreesWithTheSoftwarePipeline)
{
  // Two planes, one for the scene and one for the object, cut a shiny sphere (its inside
  // shows, lit two-sided, on both paths).
  Scene scene = shinyScene("blinn");
  ShadingSettings s = ShadingSettings::fromScene(scene);
  s.ClipPlanes.push_back(ClipPlane::parse("0,1,0,0.2"));
  s.Objects["ball"].ClipPlanes.push_back(ClipPlane::parse("-1,0,-1,0.3"));
  s.store(scene);
  GpuView gpu;
  auto gl = gpu.render(scene, ShadingModel::Phong);
  const SoftwareFrame frame = software(scene, ShadingModel::Phong);
  const auto cmp = SoftwareImageComparison::compare(
    frame.Image, gl, SoftwareImageComparison::objectIds(frame), 16, 1);
  EXPECT_LT(cmp.Fraction, 0.01) << cmp.Differing << " of " << cmp.Compared << " pixels differ";
  EXPECT_GT(frame.Stats.Clipped, 0u);
  EXPECT_GT(frame.Stats.Rejected, 0u);
  // The cut really removed something: fewer object pixels than without planes.
  const SoftwareFrame whole = software(shinyScene("blinn"), ShadingModel::Phong);
  EXPECT_LT(frame.Stats.PixelsWritten, whole.Stats.PixelsWritten * 0.9);
}
