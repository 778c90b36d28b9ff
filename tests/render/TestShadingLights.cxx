// SPDX-License-Identifier: GPL-3.0-or-later
// The scene shading section's lights and the default highlight colour: the GPU path (the
// CLI's HeadlessRenderer, which applies the section) against the software pipeline, which
// reads the same section by itself (SoftwareRenderer::render(const Scene&, ...)).
#include "pxHeadlessRenderer.h"
#include "pxScene.h"
#include "pxShadingSettings.h"
#include "pxSoftwareImageComparison.h"
#include "pxSoftwareRenderer.h"

#include <vtkImageData.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>

using namespace parallax;

namespace
{
constexpr int W = 240;
constexpr int H = 180;

RenderOptions gpuOptions(const std::string& shading = "")
{
  RenderOptions o;
  o.Width = W;
  o.Height = H;
  o.Shading = shading;
  return o;
}

/** A shiny sphere and a box on black, with the given shading section (JSON; "" none). */
Scene litScene(const std::string& section,
  const Color3& colour = { 0.8, 0.3, 0.2 },
  bool withBox = true)
{
  Scene s;
  s.Name = "lights";
  s.Back.Gradient = false;
  s.Back.Bottom = s.Back.Top = { 0, 0, 0 };
  Node ball;
  ball.Name = "ball";
  ball.Object.Type = ObjectSpec::Kind::Source;
  ball.Object.Source = "sphere";
  ball.Object.Params = { { "theta_resolution", { 64 } }, { "phi_resolution", { 32 } } };
  ball.Look.Color = colour;
  ball.Look.Specular = 0.6;
  ball.Look.SpecularPower = 30;
  s.add(ball);
  if (withBox)
  {
    Node box;
    box.Name = "box";
    box.Object.Type = ObjectSpec::Kind::Source;
    box.Object.Source = "cube";
    box.Look.Color = { 0.3, 0.6, 0.9 };
    box.Look.Specular = 0.4;
    box.Xform.Translate = { 1.2, -0.3, -0.5 };
    box.Xform.Scale = { 0.6, 0.6, 0.6 };
    s.add(box);
  }
  CameraSpec cam;
  cam.Position = { 0.4, 0.3, 3.6 };
  cam.FocalPoint = { 0.3, 0, 0 };
  s.Camera = cam;
  if (!section.empty())
  {
    ShadingSettings::fromJson(section, "test").store(s);
  }
  return s;
}

// Three lights, none of them like the light kit: a coloured world light from the left, a
// camera light from above and a point light to the lower right.
const char* const ThreeLights = R"({ "lights": [
  { "type": "directional", "direction": [-1, 0.2, 0.6], "frame": "world",
    "color": [1, 0.8, 0.6], "intensity": 0.9 },
  { "type": "directional", "direction": [0, 1, 0.3], "frame": "camera",
    "color": [0.6, 0.7, 1], "intensity": 0.6 },
  { "type": "point", "position": [2, -1.5, 2.5], "intensity": 0.7 } ] })";

SoftwareFrame software(const Scene& scene,
  ShadingModel model = ShadingModel::Phong,
  bool sceneLights = true)
{
  SoftwareRenderer renderer;
  SoftwareOptions options;
  options.Shading = model;
  options.TriangleIds = true;
  options.SceneLights = sceneLights;
  // Nothing else from the section is copied here: render(scene) reads the lights itself.
  return renderer.render(scene, renderer.camera(scene, W, H), options);
}

int maxChannel(vtkImageData* image, int channel)
{
  auto* p = static_cast<unsigned char*>(image->GetScalarPointer());
  int out = 0;
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    out = std::max(out, static_cast<int>(p[3 * i + channel]));
  }
  return out;
}
} // namespace

TEST(ShadingLights, SectionLightsLightBothPathsAlike)
{
  // Tolerance (as the other agreement tests, modules/SoftwareRender/README.md): of the pixels
  // more than 1 px away from an object edge in the software image, fewer than 1 % may differ
  // by more than 16/255 in a channel.
  const Scene scene = litScene(ThreeLights);
  HeadlessRenderer gpu;
  for (ShadingModel model : { ShadingModel::Phong, ShadingModel::Gouraud, ShadingModel::Flat })
  {
    const std::string name = shadingModelName(model);
    auto gl = gpu.render(scene, gpuOptions(name));
    const SoftwareFrame frame = software(scene, model);
    const auto cmp = SoftwareImageComparison::compare(
      frame.Image, gl, SoftwareImageComparison::objectIds(frame), 16, 1);
    EXPECT_LT(cmp.Fraction, 0.01) << name << ": " << cmp.Differing << " of " << cmp.Compared
                                  << " pixels differ (max " << cmp.MaxDifference << ")";
    EXPECT_GT(cmp.Compared, 20000u) << name;
    if (model == ShadingModel::Phong)
    {
      // The lights matter: the software image under the light kit instead is far off (more
      // than ten times the tolerance; about 20 % of the pixels differ).
      const SoftwareFrame kit = software(scene, model, false);
      const auto off = SoftwareImageComparison::compare(
        kit.Image, gl, SoftwareImageComparison::objectIds(kit), 16, 1);
      EXPECT_GT(off.Fraction, 0.1) << "the section's lights change nothing";
    }
  }
}

TEST(ShadingLights, DefaultHighlightHasTheObjectColourOnBothPaths)
{
  // Only the highlight: ka = kd = 0, ks = 1, one camera headlight of intensity 1. At the
  // sphere's centre N = L = V, so R.V = 1 and the pixel is ks Cs exactly: the object's colour
  // (0.8, 0.3, 0.2) when no specular_color is set (VTK's vtkProperty::SetColor), white when
  // it is [1, 1, 1].
  auto section = [](const std::string& colour)
  {
    return std::string(R"({ "lights": [ { "type": "directional", "direction": [0, 0, 1],
      "frame": "camera" } ], "objects": { "ball": { "material": { "ambient": 0, "diffuse": 0,
      "specular": 1, "specular_power": 10)") +
           colour + "} } } }";
  };
  Scene scene = litScene(section(""));
  scene.Camera->Position = { 0, 0, 3 };
  scene.Camera->FocalPoint = { 0, 0, 0 };
  Scene white = litScene(section(R"(, "specular_color": [1, 1, 1])"));
  white.Camera = scene.Camera;
  HeadlessRenderer gpu;
  const double expected[2][3] = { { 0.8 * 255, 0.3 * 255, 0.2 * 255 }, { 255, 255, 255 } };
  int which = 0;
  for (const Scene* s : { &scene, &white })
  {
    auto gl = gpu.render(*s, gpuOptions());
    const SoftwareFrame frame = software(*s);
    auto* g = static_cast<unsigned char*>(gl->GetScalarPointer(W / 2, H / 2, 0));
    auto* c = static_cast<unsigned char*>(frame.Image->GetScalarPointer(W / 2, H / 2, 0));
    for (int ch = 0; ch < 3; ++ch)
    {
      // The pixel centre is half a pixel off the sphere's centre: (R.V)^10 > 0.9999.
      EXPECT_NEAR(g[ch], expected[which][ch], 2.0) << "gpu, case " << which << ", channel " << ch;
      EXPECT_NEAR(c[ch], expected[which][ch], 2.0)
        << "software, case " << which << ", channel " << ch;
    }
    ++which;
  }
}

TEST(ShadingLights, RedObjectHasNoGreenWithoutASection)
{
  // Without a shading section (VTK's light kit, the material's ks and n): a pure red sphere
  // reflects no green or blue anywhere on either path, highlight included. A white highlight
  // (the software pipeline's old default) would put green and blue into it.
  const Scene scene = litScene("", { 1, 0, 0 }, false);
  HeadlessRenderer gpu;
  auto gl = gpu.render(scene, gpuOptions());
  const SoftwareFrame frame = software(scene);
  EXPECT_GT(maxChannel(gl, 0), 200);
  EXPECT_GT(maxChannel(frame.Image, 0), 200);
  for (int ch : { 1, 2 })
  {
    EXPECT_EQ(maxChannel(gl, ch), 0) << "gpu channel " << ch;
    EXPECT_EQ(maxChannel(frame.Image, ch), 0) << "software channel " << ch;
  }
  const auto cmp = SoftwareImageComparison::compare(
    frame.Image, gl, SoftwareImageComparison::objectIds(frame), 16, 1);
  EXPECT_LT(cmp.Fraction, 0.01) << cmp.Differing << " of " << cmp.Compared << " pixels differ";
}

TEST(ShadingLights, GouraudAgreesWithPhongWhereLightingIsLinear)
{
  // A flat square under a light at infinity without highlight: N.L is the same everywhere,
  // so lighting at the corners and interpolating (true Gouraud) gives what lighting every
  // pixel (Phong) gives: no pixel may differ by more than 1/255 (rounding). With a shiny
  // coarse sphere they differ (TestRenderScenes: GpuShadingModelsAgreeWithTheSoftwarePipeline).
  Scene s;
  s.Back.Gradient = false;
  s.Back.Bottom = s.Back.Top = { 0, 0, 0 };
  Node quad;
  quad.Name = "quad";
  quad.Object.Type = ObjectSpec::Kind::Source;
  quad.Object.Source = "plane";
  quad.Look.Color = { 0.9, 0.7, 0.4 };
  quad.Look.Specular = 0.0;
  quad.Xform.Rotate = { -30, 20, 0 };
  s.add(quad);
  CameraSpec cam;
  cam.Position = { 0, 0, 2 };
  s.Camera = cam;
  ShadingSettings::fromJson(R"({ "lights": [ { "type": "directional",
    "direction": [0.5, 0.3, 1], "frame": "world" } ] })",
    "test")
    .store(s);
  HeadlessRenderer gpu;
  auto gouraud = gpu.render(s, gpuOptions("gouraud"));
  auto phong = gpu.render(s, gpuOptions("phong"));
  auto* g = static_cast<unsigned char*>(gouraud->GetScalarPointer());
  auto* p = static_cast<unsigned char*>(phong->GetScalarPointer());
  int worst = 0;
  std::size_t lit = 0;
  for (vtkIdType i = 0; i < 3 * gouraud->GetNumberOfPoints(); ++i)
  {
    worst = std::max(worst, std::abs(static_cast<int>(g[i]) - static_cast<int>(p[i])));
    lit += p[i] > 0;
  }
  EXPECT_LE(worst, 1);
  EXPECT_GT(lit, 3u * 5000u) << "the square is not in the view";
}
