// SPDX-License-Identifier: GPL-3.0-or-later
// Wall-clock speed-up of the software pipeline with 2 threads (seed IV.3 "Partition"), as
// Google Benchmarks with UseRealTime, so that 1 and 2 threads can be interleaved at random
// and given as medians of many repetitions (docs/benchmarks/Rendering.md):
//   BM_DemoScene/threads:N   the demo scene at 1280x720, the whole pipeline
//   BM_VertexStage/threads:N a 1-million-triangle sphere at 320x180, where stages 1-4 (per
//                            vertex and per triangle; threaded) dominate
//   BM_DemoSceneNoCache/threads:N  the demo scene with the cells traversed every frame
//                            (SoftwareOptions::CacheTopology off: the path before the cache)
//   BM_DemoSpeedUpPaired     1 and 2 threads back to back in every iteration: the paired
//                            speed-up (counter speedup), robust against a drifting machine
//   BM_LlvmpipeDemo          the same scene, camera and size through OpenGL on OSMesa (Mesa
//                            llvmpipe, its own threads: LP_NUM_THREADS, all cores by default),
//                            shaders compiled before timing, Render() + WaitForCompletion()
// Counters: geometry_ms (stages 1-4) and raster_ms (stages 5-7), wall clock per frame,
// cpu_ms (CPU time of all the renderer's threads, SoftwareStatistics::CpuSeconds),
// critical_ms (the critical-path CPU time, SoftwareStatistics::CriticalCpuSeconds).
// Every frame is followed by a pause of --pause_ms=N (default 10) outside the timed region.
// Recommended (one line):
//   px-bench-software-threads --benchmark_repetitions=15
//     --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true
#include "pxGeometryCache.h"
#include "pxOffscreenWindow.h"
#include "pxScene.h"
#include "pxSceneFile.h"
#include "pxSceneRenderer.h"
#include "pxSoftwareRenderer.h"

#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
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

/**
 * Milliseconds of sleep after every frame, outside the timed region (--pause_ms=N, default
 * 10). Under `chrt -f 1` a run that keeps both cores busy would exceed the kernel's real-time
 * budget (sched_rt_runtime_us, 95 % of every second per CPU) and be throttled for the rest of
 * the second, which would fall on whichever configuration is running then.
 */
int PauseMs = 10;

/** Rows per band of the image partition: PX_BENCH_BAND_ROWS, else the options' default. */
int BandRows()
{
  const char* v = std::getenv("PX_BENCH_BAND_ROWS");
  return v && *v ? std::atoi(v) : SoftwareOptions().BandRows;
}

/** PX_BENCH_BINNED=0: the threads draw their interleaved bands unbinned (A/B runs). */
bool BinnedBands()
{
  const char* v = std::getenv("PX_BENCH_BINNED");
  return v && *v ? std::atoi(v) != 0 : SoftwareOptions().BinnedBands;
}

void pause(benchmark::State& state)
{
  if (PauseMs > 0)
  {
    state.PauseTiming();
    std::this_thread::sleep_for(std::chrono::milliseconds(PauseMs));
    state.ResumeTiming();
  }
}

void run(benchmark::State& state, const Workload& w, bool cacheTopology = true)
{
  SoftwareOptions options;
  options.Threads = static_cast<int>(state.range(0));
  options.CacheTopology = cacheTopology;
  options.BandRows = BandRows();
  options.BinnedBands = BinnedBands();
  double geometry = 0, raster = 0, cpu = 0, critical = 0;
  for (auto _ : state)
  {
    {
      const SoftwareFrame f = SoftwareRenderer::render(w.Meshes, w.Camera, options);
      benchmark::DoNotOptimize(f.Stats.PixelsWritten);
      geometry += f.Stats.GeometrySeconds;
      raster += f.Stats.RasterSeconds;
      cpu += f.Stats.CpuSeconds;
      critical += f.Stats.CriticalCpuSeconds;
    } // the frame is freed inside the timed region
    pause(state);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["geometry_ms"] = 1000.0 * geometry / n;
  state.counters["raster_ms"] = 1000.0 * raster / n;
  state.counters["cpu_ms"] = 1000.0 * cpu / n;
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

void BM_DemoSceneNoCache(benchmark::State& state)
{
  run(state, demo(), false);
}

/**
 * Paired: every iteration renders the demo with 1 and with 2 threads back to back (the order
 * alternating), so that both see the same state of a machine whose speed drifts; speedup is
 * the repetition's 1-thread time over its 2-thread time (its median over the repetitions
 * is the paired estimate), t1_ms and t2_ms the mean frame times.
 */
void BM_DemoSpeedUpPaired(benchmark::State& state)
{
  const Workload& w = demo();
  SoftwareOptions one, two;
  one.Threads = 1;
  two.Threads = 2;
  two.BandRows = BandRows();
  two.BinnedBands = BinnedBands();
  double t[2] = { 0, 0 };
  int i = 0;
  for (auto _ : state)
  {
    double frame[2] = { 0, 0 };
    for (int k = 0; k < 2; ++k)
    {
      const int which = (i + k) % 2; // 0: 1 thread, 1: 2 threads
      const auto t0 = std::chrono::steady_clock::now();
      {
        const SoftwareFrame f = SoftwareRenderer::render(w.Meshes, w.Camera, which ? two : one);
        benchmark::DoNotOptimize(f.Stats.PixelsWritten);
      }
      frame[which] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (PauseMs > 0)
      {
        std::this_thread::sleep_for(std::chrono::milliseconds(PauseMs));
      }
    }
    ++i;
    t[0] += frame[0];
    t[1] += frame[1];
    state.SetIterationTime(frame[0] + frame[1]);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["t1_ms"] = 1000.0 * t[0] / n;
  state.counters["t2_ms"] = 1000.0 * t[1] / n;
  state.counters["speedup"] = t[1] > 0 ? t[0] / t[1] : 0.0;
}

/** The demo scene through OpenGL (OSMesa), set up as px-bench-shading and the CLI do. */
void BM_LlvmpipeDemo(benchmark::State& state)
{
  static GeometryCache cache;
  const Scene scene = SceneFile::load(PARALLAX_DEMO_SCENE);
  const SoftwareCamera& sw = demo().Camera;
  OffscreenWindow window(sw.Width, sw.Height);
  vtkGenericOpenGLRenderWindow* rw = window.window();
  vtkNew<vtkRenderer> renderer;
  rw->AddRenderer(renderer);
  SceneRenderer staged(renderer, cache);
  staged.build(scene);
  staged.applySettings(scene);
  renderer->ResetCameraClippingRange();
  rw->Render(); // compile the shaders, upload the buffers
  rw->WaitForCompletion();
  int i = 0;
  for (auto _ : state)
  {
    // Half a degree back and forth: a new view every frame, the same two views throughout.
    renderer->GetActiveCamera()->Azimuth(i++ % 2 ? 0.5 : -0.5);
    rw->Render();
    rw->WaitForCompletion();
    pause(state);
  }
  state.counters["Mpixel/s"] =
    benchmark::Counter(sw.Width * sw.Height * 1e-6 * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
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

BENCHMARK(BM_DemoSceneNoCache)
  ->ArgName("threads")
  ->Arg(1)
  ->Arg(2)
  ->UseRealTime()
  ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LlvmpipeDemo)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DemoSpeedUpPaired)->UseManualTime()->Unit(benchmark::kMillisecond);

int main(int argc, char** argv)
{
  benchmark::Initialize(&argc, argv);
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a.rfind("--pause_ms=", 0) == 0)
    {
      PauseMs = std::max(0, std::atoi(a.c_str() + 11));
    }
    else
    {
      std::cerr << "px-bench-software-threads: unknown argument " << a
                << " (Google Benchmark's --benchmark_* flags and --pause_ms=N)\n";
      return 2;
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
