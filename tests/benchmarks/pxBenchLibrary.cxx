// SPDX-License-Identifier: GPL-3.0-or-later
//
// px-bench-library: Google Benchmark timings of the library operations a user waits for
// (loading a scene file, reading data files, building renderable surfaces, rendering a frame).
// See tests/benchmarks/README.md and docs/benchmarks.md. Never run by ctest.
#include "pxError.h"
#include "pxGeometryCache.h"
#include "pxHeadlessRenderer.h"
#include "pxReaderRegistry.h"
#include "pxScene.h"
#include "pxSceneFile.h"

#include <benchmark/benchmark.h>

#include <vtkDataObject.h>
#include <vtkDataSet.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPLYWriter.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataWriter.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>

using namespace parallax;
namespace fs = std::filesystem;

namespace
{
const std::string DataDir = PARALLAX_TEST_DATA_DIR;
const std::string DemoScene = PARALLAX_DEMO_SCENE;
const std::string TurbineBlade =
  std::string(PARALLAX_SHARED_DATA_DIR) + "/datasets/meshes/turbineblade.ply";

/** Copies of tests/data/cube1.off in other formats, written at start-up (see main). */
std::string ConvertedDir;

double msSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
    .count();
}

void BM_SceneFileLoad_Demo(benchmark::State& state)
{
  for (auto _ : state)
  {
    Scene scene = SceneFile::load(DemoScene);
    benchmark::DoNotOptimize(scene.size());
  }
}

/** ReaderRegistry::read of one file; counts its points. */
void BM_ReaderRegistryRead(benchmark::State& state, const std::string& path)
{
  vtkIdType points = 0;
  for (auto _ : state)
  {
    vtkSmartPointer<vtkDataObject> data = ReaderRegistry::instance().read(path);
    points =
      vtkDataSet::SafeDownCast(data) ? vtkDataSet::SafeDownCast(data)->GetNumberOfPoints() : 0;
    benchmark::DoNotOptimize(data.Get());
  }
  state.counters["points"] = static_cast<double>(points);
  std::error_code ec;
  state.counters["file_MB"] = static_cast<double>(fs::file_size(path, ec)) / 1e6;
}

/** A fresh cache per iteration: read, surface and normals, as the first view of a file. */
void BM_GeometryCacheSurface(benchmark::State& state, const std::string& path)
{
  vtkIdType polys = 0;
  for (auto _ : state)
  {
    GeometryCache cache;
    vtkSmartPointer<vtkPolyData> surface = cache.file(path);
    polys = surface->GetNumberOfPolys();
    benchmark::DoNotOptimize(surface.Get());
  }
  state.counters["triangles"] = static_cast<double>(polys);
}

RenderOptions sized(int width, int height)
{
  RenderOptions options;
  options.Width = width;
  options.Height = height;
  return options;
}

/**
 * A new HeadlessRenderer per iteration: new OSMesa context, geometry read and built, shaders
 * compiled. The reported time is the frame only (vtkRenderWindow::Render); "setup_ms" adds
 * the context, the geometry and the read-back.
 */
void BM_Render_First(benchmark::State& state, const Scene& scene)
{
  const RenderOptions options = sized(1280, 720);
  double setup = 0.0;
  for (auto _ : state)
  {
    const auto start = std::chrono::steady_clock::now();
    HeadlessRenderer renderer;
    vtkSmartPointer<vtkImageData> image = renderer.render(scene, options);
    benchmark::DoNotOptimize(image.Get());
    state.SetIterationTime(renderer.lastFrameMilliseconds() / 1000.0);
    setup += msSince(start) - renderer.lastFrameMilliseconds();
  }
  state.counters["setup_ms"] = benchmark::Counter(setup, benchmark::Counter::kAvgIterations);
}

/** The same renderer again: warm context, cached geometry and compiled shaders. */
void BM_Render_Warm(benchmark::State& state, const Scene& scene, int width, int height)
{
  const RenderOptions options = sized(width, height);
  HeadlessRenderer renderer;
  renderer.render(scene, options);
  double setup = 0.0;
  for (auto _ : state)
  {
    const auto start = std::chrono::steady_clock::now();
    vtkSmartPointer<vtkImageData> image = renderer.render(scene, options);
    benchmark::DoNotOptimize(image.Get());
    state.SetIterationTime(renderer.lastFrameMilliseconds() / 1000.0);
    setup += msSince(start) - renderer.lastFrameMilliseconds();
  }
  state.counters["setup_ms"] = benchmark::Counter(setup, benchmark::Counter::kAvgIterations);
}

/** Write cube1.off, as read by the OpenMesh reader, as .vtp and .ply for the reader race. */
void convertCube(const std::string& dir)
{
  vtkSmartPointer<vtkDataObject> data = ReaderRegistry::instance().read(DataDir + "/cube1.off");
  vtkPolyData* poly = vtkPolyData::SafeDownCast(data);
  if (!poly)
  {
    throw Error("cube1.off", "the OpenMesh reader did not produce polydata");
  }
  {
    vtkNew<vtkXMLPolyDataWriter> w; // VTK's defaults: appended, zlib-compressed
    w->SetInputData(poly);
    w->SetFileName((dir + "/cube1.vtp").c_str());
    w->Write();
  }
  {
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetInputData(poly);
    w->SetFileName((dir + "/cube1-raw.vtp").c_str());
    w->SetCompressorTypeToNone();
    w->SetDataModeToAppended();
    w->EncodeAppendedDataOff();
    w->Write();
  }
  {
    vtkNew<vtkPLYWriter> w;
    w->SetInputData(poly);
    w->SetFileName((dir + "/cube1-binary.ply").c_str());
    w->SetFileTypeToBinary();
    w->Write();
  }
  {
    vtkNew<vtkPLYWriter> w;
    w->SetInputData(poly);
    w->SetFileName((dir + "/cube1-ascii.ply").c_str());
    w->SetFileTypeToASCII();
    w->Write();
  }
}
} // namespace

int main(int argc, char** argv)
{
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv))
  {
    return 1;
  }

  std::string tmpl = (fs::temp_directory_path() / "px-bench-XXXXXX").string();
  if (!::mkdtemp(tmpl.data()))
  {
    std::perror("px-bench-library: mkdtemp");
    return 1;
  }
  ConvertedDir = tmpl;
  int status = 0;
  try
  {
    convertCube(ConvertedDir);
    const Scene demo = SceneFile::load(DemoScene);
    const bool haveBlade = fs::exists(TurbineBlade);
    const Scene blade = haveBlade ? Scene::fromDataFile(TurbineBlade) : Scene();

    benchmark::RegisterBenchmark("SceneFile::load/demo", BM_SceneFileLoad_Demo)
      ->Unit(benchmark::kMicrosecond);
    const std::pair<const char*, std::string> reads[] = {
      { "ReaderRegistry::read/cube1.off(OpenMesh)", DataDir + "/cube1.off" },
      { "ReaderRegistry::read/cube1-ascii.ply(VTK)", ConvertedDir + "/cube1-ascii.ply" },
      { "ReaderRegistry::read/cube1-binary.ply(VTK)", ConvertedDir + "/cube1-binary.ply" },
      { "ReaderRegistry::read/cube1.vtp(VTK,zlib)", ConvertedDir + "/cube1.vtp" },
      { "ReaderRegistry::read/cube1-raw.vtp(VTK,raw)", ConvertedDir + "/cube1-raw.vtp" },
      { "ReaderRegistry::read/cloud_bin_0.pcd(PCL)", DataDir + "/cloud_bin_0.pcd" },
    };
    for (const auto& [name, path] : reads)
    {
      benchmark::RegisterBenchmark(name, BM_ReaderRegistryRead, path)
        ->Unit(benchmark::kMillisecond);
    }
    if (haveBlade)
    {
      benchmark::RegisterBenchmark(
        "ReaderRegistry::read/turbineblade.ply(VTK)", BM_ReaderRegistryRead, TurbineBlade)
        ->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark(
        "GeometryCache::file/turbineblade.ply", BM_GeometryCacheSurface, TurbineBlade)
        ->Unit(benchmark::kMillisecond);
    }
    else
    {
      std::cerr << "px-bench-library: " << TurbineBlade
                << " is absent: skipping the turbine blade benchmarks\n";
    }
    benchmark::RegisterBenchmark(
      "HeadlessRenderer::render/demo/1280x720/first", BM_Render_First, demo)
      ->Unit(benchmark::kMillisecond)
      ->UseManualTime();
    benchmark::RegisterBenchmark(
      "HeadlessRenderer::render/demo/1280x720/warm", BM_Render_Warm, demo, 1280, 720)
      ->Unit(benchmark::kMillisecond)
      ->UseManualTime();
    // Where a frame's time goes: a quarter of the pixels, and no geometry at all (the
    // gradient background, clears and llvmpipe's per-frame cost).
    benchmark::RegisterBenchmark(
      "HeadlessRenderer::render/demo/640x360/warm", BM_Render_Warm, demo, 640, 360)
      ->Unit(benchmark::kMillisecond)
      ->UseManualTime();
    // The demo with its one translucent object (the orbit ring) made opaque: what VTK's
    // translucent pass costs on llvmpipe.
    Scene opaque = demo;
    for (NodeId id : opaque.depthFirst())
    {
      opaque.at(id).Look.Opacity = 1.0;
    }
    benchmark::RegisterBenchmark(
      "HeadlessRenderer::render/demo-opaque/1280x720/warm", BM_Render_Warm, opaque, 1280, 720)
      ->Unit(benchmark::kMillisecond)
      ->UseManualTime();
    benchmark::RegisterBenchmark(
      "HeadlessRenderer::render/empty/1280x720/warm", BM_Render_Warm, Scene(), 1280, 720)
      ->Unit(benchmark::kMillisecond)
      ->UseManualTime();
    if (haveBlade)
    {
      benchmark::RegisterBenchmark(
        "HeadlessRenderer::render/turbineblade/1280x720/warm", BM_Render_Warm, blade, 1280, 720)
        ->Unit(benchmark::kMillisecond)
        ->UseManualTime();
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
  }
  catch (const std::exception& e)
  {
    std::cerr << "px-bench-library: " << e.what() << "\n";
    status = 1;
  }
  std::error_code ec;
  fs::remove_all(ConvertedDir, ec);
  return status;
}
