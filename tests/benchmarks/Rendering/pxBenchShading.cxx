// SPDX-License-Identifier: GPL-3.0-or-later
// Frame times of flat, true Gouraud, Phong and hybrid shading on a 1-million-triangle sphere at
// 1280x720: the GPU path (OSMesa, Mesa llvmpipe) and the software pipeline (1 and 2 threads),
// in one run, medians of wall and CPU time. Usage:
//   px-bench-shading [--size WxH] [--resolution THETA,PHI] [--repeat N] [--models a,b,..]
//                    [--pause-ms MS]
#include "pxGeometryCache.h"
#include "pxGpuShading.h"
#include "pxOffscreenWindow.h"
#include "pxScene.h"
#include "pxSceneRenderer.h"
#include "pxSoftwareRenderer.h"

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

using namespace parallax;

namespace
{
double cpuSeconds()
{
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double loadAverage()
{
  std::ifstream in("/proc/loadavg");
  double l = 0.0;
  in >> l;
  return l;
}

struct Timing
{
  double WallMs = 0.0;
  double CpuMs = 0.0;
};

/**
 * Milliseconds of sleep before every timed frame (--pause-ms, default 250): keeps a run under
 * `chrt -f 1` below the kernel's real-time budget (95 % of each second per CPU), which would
 * otherwise throttle whichever frame is running when it is used up.
 */
int PauseMs = 250;

template<typename F>
Timing time(int repeat, F&& frame)
{
  std::vector<double> wall, cpu;
  for (int i = 0; i < repeat; ++i)
  {
    std::this_thread::sleep_for(std::chrono::milliseconds(PauseMs));
    const double c0 = cpuSeconds();
    const auto t0 = std::chrono::steady_clock::now();
    frame(i);
    const auto t1 = std::chrono::steady_clock::now();
    wall.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    cpu.push_back(1000.0 * (cpuSeconds() - c0));
  }
  return { median(wall), median(cpu) };
}
} // namespace

int main(int argc, char** argv)
{
  int w = 1280, h = 720, theta = 1000, phi = 502, repeat = 5;
  std::vector<ShadingModel> models = {
    ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong, ShadingModel::Hybrid
  };
  for (int i = 1; i + 1 < argc; i += 2)
  {
    const std::string a = argv[i];
    if (a == "--size")
    {
      std::sscanf(argv[i + 1], "%dx%d", &w, &h);
    }
    else if (a == "--resolution")
    {
      std::sscanf(argv[i + 1], "%d,%d", &theta, &phi);
    }
    else if (a == "--pause-ms")
    {
      PauseMs = std::max(0, std::atoi(argv[i + 1]));
    }
    else if (a == "--repeat")
    {
      repeat = std::max(1, std::atoi(argv[i + 1]));
    }
    else if (a == "--models")
    {
      models.clear();
      std::string list = argv[i + 1];
      std::size_t start = 0;
      while (start <= list.size())
      {
        const std::size_t end = std::min(list.find(',', start), list.size());
        ShadingModel m;
        if (!parseShadingModel(list.substr(start, end - start), m))
        {
          std::cerr << "unknown model in --models\n";
          return 2;
        }
        models.push_back(m);
        start = end + 1;
      }
    }
    else
    {
      std::cerr << "usage: px-bench-shading [--size WxH] [--resolution T,P] [--repeat N] "
                   "[--models flat,gouraud,phong,hybrid] [--pause-ms MS]\n";
      return 2;
    }
  }

  Scene scene;
  Node ball;
  ball.Name = "ball";
  ball.Object.Type = ObjectSpec::Kind::Source;
  ball.Object.Source = "sphere";
  ball.Object.Params = { { "theta_resolution", { double(theta) } },
    { "phi_resolution", { double(phi) } } };
  ball.Look.Specular = 0.5;
  scene.add(ball);
  CameraSpec cam;
  cam.Position = { 0, 0, 2.2 };
  scene.Camera = cam;

  GeometryCache cache;
  SoftwareRenderer software(cache);
  const std::vector<SoftwareMesh> meshes = software.meshes(scene);
  const vtkIdType triangles = meshes.front().Surface->GetNumberOfPolys();
  const SoftwareCamera camera = software.camera(scene, w, h);

  OffscreenWindow window(w, h);
  vtkGenericOpenGLRenderWindow* rw = window.window();
  vtkNew<vtkRenderer> renderer;
  rw->AddRenderer(renderer);
  SceneRenderer staged(renderer, cache);
  staged.build(scene);
  staged.applySettings(scene);
  renderer->ResetCameraClippingRange();

  std::printf("# %d x %d, sphere %d x %d: %lld triangles, %d frames per median, load %.1f\n",
    w,
    h,
    theta,
    phi,
    static_cast<long long>(triangles),
    repeat,
    loadAverage());
  std::printf("%-8s %12s %12s %12s %12s %12s %12s %12s %9s %9s\n",
    "model",
    "gpu-wall-ms",
    "gpu-cpu-ms",
    "sw1-wall-ms",
    "sw1-cpu-ms",
    "sw2-wall-ms",
    "sw2-cpu-ms",
    "sw2-crit-ms",
    "sw1/gpu",
    "cpu-ratio");
  for (ShadingModel model : models)
  {
    vtkActor* actor = staged.actor(scene.roots().front());
    applyShadingModel(actor, model);
    rw->Render(); // compile the shaders, upload the buffers
    const Timing gpu = time(repeat,
      [&](int i)
      {
        // A new view every frame (VTK draws anyway; this also defeats any caching).
        renderer->GetActiveCamera()->Azimuth(i % 2 ? 0.5 : -0.5);
        rw->Render();
        rw->WaitForCompletion();
      });
    Timing sw[2];
    std::vector<double> critical;
    for (int t = 0; t < 2; ++t)
    {
      SoftwareOptions options;
      options.Shading = model;
      options.Threads = t + 1;
      sw[t] = time(repeat,
        [&](int)
        {
          const SoftwareFrame f = SoftwareRenderer::render(meshes, camera, options);
          if (t == 1)
          {
            critical.push_back(1000.0 * f.Stats.CriticalCpuSeconds);
          }
        });
    }
    std::printf("%-8s %12.1f %12.1f %12.1f %12.1f %12.1f %12.1f %12.1f %9.2f %9.2f\n",
      shadingModelName(model),
      gpu.WallMs,
      gpu.CpuMs,
      sw[0].WallMs,
      sw[0].CpuMs,
      sw[1].WallMs,
      sw[1].CpuMs,
      median(critical),
      sw[0].WallMs / gpu.WallMs,
      sw[0].CpuMs / gpu.CpuMs);
    std::fflush(stdout);
  }
  std::printf("# load %.1f at the end\n", loadAverage());
  return 0;
}
