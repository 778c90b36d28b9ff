// SPDX-License-Identifier: GPL-3.0-or-later
// Wall-clock speed-up of the software pipeline with 2 threads (seed IV.3 "Partition"), as
// Google Benchmarks with UseRealTime, so that 1 and 2 threads can be interleaved at random
// and given as medians of many repetitions (docs/benchmarks/Rendering.md):
//   BM_DemoScene/threads:N   the demo scene at 1280x720, the whole pipeline
//   BM_VertexStage/threads:N a 1-million-triangle sphere at 320x180, where stages 1-4 (per
//                            vertex and per triangle; threaded) dominate
// Counters: geometry_ms (stages 1-4) and raster_ms (stages 5-7), wall clock per frame,
// critical_ms (the critical-path CPU time, SoftwareStatistics::CriticalCpuSeconds).
// Recommended (one line):
//   px-bench-software-threads --benchmark_repetitions=15
//     --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true
#include "pxGeometryCache.h"
#include "pxScene.h"
#include "pxSceneFile.h"
#include "pxSoftwareRenderer.h"

#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

using namespace parallax;

namespace
{
struct Workload
{
  std::vector<SoftwareMesh> Meshes;
  SoftwareCamera Camera;
};

const Workload& demo()
{
  static const Workload w = []
  {
    Workload out;
    static GeometryCache cache;
    SoftwareRenderer renderer(cache);
    const Scene scene = SceneFile::load(PARALLAX_DEMO_SCENE);
    out.Meshes = renderer.meshes(scene);
    out.Camera = renderer.camera(scene, 1280, 720);
    return out;
  }();
  return w;
}

const Workload& sphere()
{
  static const Workload w = []
  {
    Workload out;
    static GeometryCache cache;
    SoftwareRenderer renderer(cache);
    Scene scene;
    Node ball;
    ball.Name = "ball";
    ball.Object.Type = ObjectSpec::Kind::Source;
    ball.Object.Source = "sphere";
    // 1000 x 502 segments: 1 000 000 triangles, 503 000 points (as px-bench-shading).
    ball.Object.Params = { { "theta_resolution", { 1000 } }, { "phi_resolution", { 502 } } };
    scene.add(ball);
    CameraSpec cam;
    cam.Position = { 0, 0, 3 };
    scene.Camera = cam;
    out.Meshes = renderer.meshes(scene);
    out.Camera = renderer.camera(scene, 320, 180);
    return out;
  }();
  return w;
}

void run(benchmark::State& state, const Workload& w)
{
  SoftwareOptions options;
  options.Threads = static_cast<int>(state.range(0));
  double geometry = 0, raster = 0, critical = 0;
  for (auto _ : state)
  {
    const SoftwareFrame f = SoftwareRenderer::render(w.Meshes, w.Camera, options);
    benchmark::DoNotOptimize(f.Stats.PixelsWritten);
    geometry += f.Stats.GeometrySeconds;
    raster += f.Stats.RasterSeconds;
    critical += f.Stats.CriticalCpuSeconds;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["geometry_ms"] = 1000.0 * geometry / n;
  state.counters["raster_ms"] = 1000.0 * raster / n;
  state.counters["critical_ms"] = 1000.0 * critical / n;
  state.counters["Mpixel/s"] =
    benchmark::Counter(w.Camera.Width * w.Camera.Height * 1e-6 * n, benchmark::Counter::kIsRate);
}

void BM_DemoScene(benchmark::State& state)
{
  run(state, demo());
}

void BM_VertexStage(benchmark::State& state)
{
  run(state, sphere());
}
} // namespace

BENCHMARK(BM_DemoScene)
  ->ArgName("threads")
  ->Arg(1)
  ->Arg(2)
  ->UseRealTime()
  ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VertexStage)
  ->ArgName("threads")
  ->Arg(1)
  ->Arg(2)
  ->UseRealTime()
  ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
