// SPDX-License-Identifier: GPL-3.0-or-later
// Frame times of vtkPxStereoPass against mono and against VTK 9.1's built-in anaglyph stereo
// (vtkRenderWindow::StereoRenderOn), on one OSMesa context, 1280x720, for 1e4..1e6 triangles,
// plus a four-wall CAVE preview (8 eye images) and the head-pose update (matrix work only).
// Run: build/bin/px-bench-stereo --benchmark_repetitions=7 --benchmark_report_aggregates_only=true
#include "pxDisplayConfiguration.h"
#include "pxHeadPose.h"
#include "pxOffAxisProjection.h"
#include "pxOffscreenWindow.h"
#include "pxStereoMode.h"
#include "vtkPxStereoPass.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkLightKit.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

using namespace parallax;

namespace
{
constexpr int Width = 1280;
constexpr int Height = 720;

/** A sphere with about `triangles` triangles (2 theta (phi - 2) + 2 theta). */
vtkSmartPointer<vtkActor> sphereActor(long triangles)
{
  const int phi = std::max(8, static_cast<int>(std::sqrt(triangles / 4.0)));
  const int theta = std::max(8, static_cast<int>(triangles / (2.0 * phi)));
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(0.1);
  sphere->SetThetaResolution(theta);
  sphere->SetPhiResolution(phi);
  sphere->Update();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

struct Fixture
{
  explicit Fixture(long triangles)
    : Window(Width, Height)
    , Actor(sphereActor(triangles))
  {
    this->Renderer->AddActor(this->Actor);
    vtkNew<vtkLightKit> kit;
    kit->AddLightsToRenderer(this->Renderer);
    this->Renderer->SetBackground(0.1, 0.1, 0.12);
    this->Window.window()->AddRenderer(this->Renderer);
    vtkCamera* cam = this->Renderer->GetActiveCamera();
    cam->SetPosition(0, 0, 0.6);
    cam->SetFocalPoint(0, 0, 0);
    this->Renderer->ResetCameraClippingRange();
  }
  OffscreenWindow Window;
  vtkNew<vtkRenderer> Renderer;
  vtkSmartPointer<vtkActor> Actor;
};

void render(benchmark::State& state, vtkGenericOpenGLRenderWindow* window)
{
  window->Render(); // warm up: shader compilation, buffer uploads
  for (auto _ : state)
  {
    window->Render(); // ends with glFinish (WindowFrameEvent)
  }
  state.SetLabel(std::to_string(state.range(0)) + " triangles");
}

void BM_MonoPlainVtk(benchmark::State& state)
{
  Fixture f(state.range(0));
  render(state, f.Window.window());
}

void stereoPass(benchmark::State& state, StereoMode mode)
{
  Fixture f(state.range(0));
  vtkNew<vtkPxStereoPass> pass;
  pass->SetStereoMode(mode);
  f.Renderer->SetPass(pass);
  render(state, f.Window.window());
  f.Renderer->SetPass(nullptr);
  pass->ReleaseGraphicsResources(f.Window.window());
}

void BM_MonoStereoPass(benchmark::State& state)
{
  stereoPass(state, StereoMode::Mono);
}

void BM_AnaglyphStereoPass(benchmark::State& state)
{
  stereoPass(state, StereoMode::AnaglyphRedCyan);
}

void BM_SideBySideStereoPass(benchmark::State& state)
{
  stereoPass(state, StereoMode::SideBySideSqueezed);
}

void BM_AnaglyphVtkBuiltin(benchmark::State& state)
{
  Fixture f(state.range(0));
  f.Window.window()->SetStereoTypeToAnaglyph();
  f.Window.window()->StereoRenderOn();
  render(state, f.Window.window());
}

/** Four-wall CAVE preview: one window, 2 x 2 viewports, each a wall in anaglyph (8 eyes). */
void BM_CavePreviewAnaglyph(benchmark::State& state)
{
  OffscreenWindow window(Width, Height);
  auto actor = sphereActor(state.range(0));
  const auto cave =
    DisplayConfiguration::load(std::string(PARALLAX_SOURCE_DIR) + "/data/displays/cave4.json");
  HeadPose head;
  head.Position = { 0.1, 1.7, 0.2 };
  vtkNew<vtkMatrix4x4> navigation; // the ball 1 m in front of the viewer, 10x bigger
  navigation->SetElement(0, 0, 10);
  navigation->SetElement(1, 1, 10);
  navigation->SetElement(2, 2, 10);
  navigation->SetElement(1, 3, 1.5);
  navigation->SetElement(2, 3, -0.8);
  std::vector<vtkSmartPointer<vtkPxStereoPass>> passes;
  for (int i = 0; i < 4; ++i)
  {
    vtkNew<vtkRenderer> r;
    r->SetViewport((i % 2) * 0.5, (i / 2) * 0.5, (i % 2) * 0.5 + 0.5, (i / 2) * 0.5 + 0.5);
    r->AddActor(actor);
    auto pass = vtkSmartPointer<vtkPxStereoPass>::New();
    pass->SetScreen(cave.Screens[static_cast<std::size_t>(i)]);
    pass->SetHeadPose(head);
    pass->SetNavigation(navigation);
    pass->SetStereoMode(StereoMode::AnaglyphRedCyan);
    r->SetPass(pass);
    passes.push_back(pass);
    window.window()->AddRenderer(r);
  }
  render(state, window.window());
  for (auto& p : passes)
  {
    p->ReleaseGraphicsResources(window.window());
  }
}

/** Head pose to new eye matrices: both eyes' view and projection for one screen. */
void BM_HeadPoseUpdate(benchmark::State& state)
{
  const Screen screen;
  HeadPose head;
  double x = 0.0;
  for (auto _ : state)
  {
    head.Position = { x, 0.02, 0.6 };
    head.Yaw = x * 10;
    x = x > 0.1 ? 0.0 : x + 1e-4;
    const auto l = OffAxisProjection::kooima(screen, head.eye(Eye::Left, 0.064), 0.05, 100);
    const auto r = OffAxisProjection::kooima(screen, head.eye(Eye::Right, 0.064), 0.05, 100);
    benchmark::DoNotOptimize(l);
    benchmark::DoNotOptimize(r);
  }
}
} // namespace

// Interleaved per size so that load changes on the shared machine hit all variants alike.
// Process CPU time: llvmpipe rasterises on worker threads, which per-thread CPU time misses.
#define PX_SIZES                                                                                   \
  ->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()
BENCHMARK(BM_MonoPlainVtk) PX_SIZES;
BENCHMARK(BM_MonoStereoPass) PX_SIZES;
BENCHMARK(BM_AnaglyphStereoPass) PX_SIZES;
BENCHMARK(BM_SideBySideStereoPass) PX_SIZES;
BENCHMARK(BM_AnaglyphVtkBuiltin) PX_SIZES;
BENCHMARK(BM_CavePreviewAnaglyph) PX_SIZES;
BENCHMARK(BM_HeadPoseUpdate)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
