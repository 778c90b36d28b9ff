// SPDX-License-Identifier: GPL-3.0-or-later
// px-bench-spatial-lod: does a 10-million-point cloud stay interactive with the point-cloud
// level of detail (vtkPxPointCloudLODFilter over parallax::PointOctree)? Renders through
// OSMesa (llvmpipe) at 1280 x 720 for a few camera distances and prints, per distance, the
// points drawn per frame, the LOD selection time, the whole frame (selection, output, upload
// and draw) and its frame rate, side by side with drawing all points with the same mapper.
// See docs/benchmarks/Spatial.md. Never a test (timings are not tests).
//
// Usage: px-bench-spatial-lod [points (default 10000000)] [frames per distance (default 9)]
//                             [point budgets, comma-separated (default 0,1000000,300000,100000)]
#include "pxOffscreenWindow.h"
#include "pxPointOctree.h"
#include "vtkPxPointCloudLODFilter.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

namespace
{
using Clock = std::chrono::steady_clock;

double ms(Clock::time_point a, Clock::time_point b)
{
  return std::chrono::duration<double, std::milli>(b - a).count();
}

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

/**
 * n points of a scanned terrain: x, y uniform in the unit square, z a smooth relief plus
 * noise (a surface, as laser scans are, not a volume).
 */
vtkSmartPointer<vtkPolyData> terrain(std::size_t n)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  std::normal_distribution<float> noise(0.f, 0.002f);
  vtkNew<vtkFloatArray> xyz;
  xyz->SetNumberOfComponents(3);
  xyz->SetNumberOfTuples(static_cast<vtkIdType>(n));
  float* p = xyz->GetPointer(0);
  for (std::size_t i = 0; i < n; ++i)
  {
    const float x = u(rng);
    const float y = u(rng);
    p[3 * i] = x;
    p[3 * i + 1] = y;
    p[3 * i + 2] = 0.08f * std::sin(7.f * x) * std::cos(5.f * y) +
                   0.03f * std::sin(23.f * x + 11.f * y) + noise(rng);
  }
  vtkNew<vtkPoints> points;
  points->SetData(xyz);
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  return poly;
}

/** One vertex cell per point (what drawing every point needs). */
void addVertices(vtkPolyData* poly)
{
  const vtkIdType n = poly->GetNumberOfPoints();
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfValues(n + 1);
  vtkNew<vtkIdTypeArray> ids;
  ids->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    offsets->SetValue(i, i);
    ids->SetValue(i, i);
  }
  offsets->SetValue(n, n);
  vtkNew<vtkCellArray> verts;
  verts->SetData(offsets, ids);
  poly->SetVerts(verts);
}

/** The LOD filter's view for camera (same construction as vtkPxPointCloudLODFilter). */
parallax::PointOctree::View viewOf(vtkCamera* camera,
  int width,
  int height,
  double threshold,
  std::size_t budget)
{
  parallax::PointOctree::View view;
  camera->GetPosition(view.Eye.data());
  const double angle = vtkMath::RadiansFromDegrees(camera->GetViewAngle());
  view.PixelsPerRadian = height / angle;
  view.PixelThreshold = threshold;
  view.PointBudget = budget;
  double planes[24];
  camera->GetFrustumPlanes(static_cast<double>(width) / height, planes);
  for (int p = 0; p < 6; ++p)
  {
    view.Planes.push_back(
      { planes[4 * p], planes[4 * p + 1], planes[4 * p + 2], planes[4 * p + 3] });
  }
  return view;
}
} // namespace

int main(int argc, char** argv)
{
  const std::size_t n = argc > 1 ? static_cast<std::size_t>(std::atoll(argv[1])) : 10000000;
  const int frames = argc > 2 ? std::max(3, std::atoi(argv[2])) : 9;
  // Point budgets to compare (0: none, the threshold alone); argv[3]: a comma-separated list.
  std::vector<std::size_t> budgets{ 0, 1000000, 300000, 100000 };
  if (argc > 3)
  {
    budgets.clear();
    for (const char* p = argv[3]; *p;)
    {
      char* end = nullptr;
      budgets.push_back(static_cast<std::size_t>(std::strtoull(p, &end, 10)));
      p = *end == ',' ? end + 1 : end;
    }
  }
  constexpr int Width = 1280;
  constexpr int Height = 720;
  constexpr double Threshold = 2.0; // the filter's default pixel threshold

  auto t0 = Clock::now();
  vtkSmartPointer<vtkPolyData> cloud = terrain(n);
  auto t1 = Clock::now();
  std::printf("points %zu (terrain, float), generated in %.0f ms\n", n, ms(t0, t1));

  parallax::OffscreenWindow offscreen(Width, Height);
  vtkGenericOpenGLRenderWindow* window = offscreen.window();
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.1, 0.1, 0.12);
  window->AddRenderer(renderer);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetViewAngle(30);
  camera->SetViewUp(0, 0, 1);

  vtkNew<vtkPxPointCloudLODFilter> lod;
  lod->SetInputData(cloud);
  lod->SetCamera(camera);
  lod->SetViewportSize(Width, Height);
  lod->SetPixelThreshold(Threshold);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(lod->GetOutputPort());
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.9, 0.85, 0.6);
  actor->GetProperty()->SetPointSize(2);
  renderer->AddActor(actor);

  // The octree is built on the first update.
  const double centre[3] = { 0.5, 0.5, 0.0 };
  const double diagonal = std::sqrt(2.0);
  const double direction[3] = { 0.35, -0.55, 0.76 }; // oblique, from above
  auto place = [&](double distance, double azimuth)
  {
    const double len = std::sqrt(
      direction[0] * direction[0] + direction[1] * direction[1] + direction[2] * direction[2]);
    camera->SetFocalPoint(centre);
    camera->SetPosition(centre[0] + distance * diagonal * direction[0] / len,
      centre[1] + distance * diagonal * direction[1] / len,
      centre[2] + distance * diagonal * direction[2] / len);
    camera->SetViewUp(0, 0, 1);
    camera->Azimuth(azimuth);
    renderer->ResetCameraClippingRange(-0.1, 1.1, -0.1, 1.1, -0.2, 0.2);
  };
  place(2.0, 0);
  t0 = Clock::now();
  lod->Update();
  t1 = Clock::now();
  std::printf("octree build + first selection: %.0f ms (%zu nodes, depth %d)\n\n",
    ms(t0, t1),
    lod->GetOctree()->nodes().size(),
    lod->GetOctree()->depth());

  for (std::size_t budget : budgets)
  {
    lod->SetPointBudget(static_cast<vtkIdType>(budget));
    std::printf("LOD, pixel threshold %.0f, point budget %zu%s, %d x %d, llvmpipe (wall ms, "
                "medians of %d frames; the camera turns 1 degree per frame)\n",
      Threshold,
      budget,
      budget == 0 ? " (none)" : "",
      Width,
      Height,
      frames);
    std::printf("%9s %12s %13s %13s %12s %9s\n",
      "distance",
      "points/frame",
      "selection ms",
      "filter ms",
      "frame ms",
      "fps");
    for (double distance : { 0.35, 0.7, 1.4, 2.8, 5.6 })
    {
      std::vector<double> select;
      std::vector<double> filter;
      std::vector<double> frame;
      std::size_t drawn = 0;
      for (int f = 0; f < frames + 1; ++f)
      {
        place(distance, f);
        const auto a = Clock::now();
        const auto selection =
          lod->GetOctree()->selectLevelOfDetail(viewOf(camera, Width, Height, Threshold, budget));
        const auto b = Clock::now();
        // A whole frame as the app does it: the filter re-selects (camera changed), the
        // mapper uploads the new points, llvmpipe draws and finishes.
        lod->Update();
        const auto c = Clock::now();
        window->Render();
        window->WaitForCompletion();
        const auto d = Clock::now();
        drawn = selection.Points.size();
        if (f > 0) // the first frame after a distance change is a warm-up
        {
          select.push_back(ms(a, b));
          filter.push_back(ms(b, c));
          frame.push_back(ms(b, d));
        }
      }
      const double frameMs = median(frame);
      std::printf("%9.2f %12zu %13.1f %13.1f %12.1f %9.1f\n",
        distance,
        drawn,
        median(select),
        median(filter),
        frameMs,
        1000.0 / frameMs);
    }
    std::printf("\n");
  }

  // The peer: every point, with the same mapper and window (uploaded once; later frames only
  // draw, the most favourable case for drawing everything).
  renderer->RemoveActor(actor);
  addVertices(cloud);
  vtkNew<vtkPolyDataMapper> allMapper;
  allMapper->SetInputData(cloud);
  allMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> allActor;
  allActor->SetMapper(allMapper);
  allActor->GetProperty()->SetColor(0.9, 0.85, 0.6);
  allActor->GetProperty()->SetPointSize(2);
  renderer->AddActor(allActor);
  std::printf("All %zu points, same window (wall ms)\n", n);
  std::printf(
    "%9s %12s %13s %12s %9s\n", "distance", "points/frame", "first frame", "frame ms", "fps");
  for (double distance : { 0.35, 1.4, 5.6 })
  {
    std::vector<double> frame;
    double first = 0;
    for (int f = 0; f < std::max(1, frames / 3) + 1; ++f)
    {
      place(distance, f);
      const auto a = Clock::now();
      window->Render();
      window->WaitForCompletion();
      const auto b = Clock::now();
      if (f == 0)
      {
        first = ms(a, b);
      }
      else
      {
        frame.push_back(ms(a, b));
      }
    }
    const double frameMs = median(frame);
    std::printf("%9.2f %12zu %13.0f %12.1f %9.2f\n", distance, n, first, frameMs, 1000.0 / frameMs);
  }
  return 0;
}
