// SPDX-License-Identifier: GPL-3.0-or-later
//
// px-bench-plain-vtk: the "plain VTK" peer of tests/benchmarks/bench_render.sh.
//
// Renders the same geometry as `parallax render` with nothing of Parallax but its OSMesa
// window glue (parallax_use_offscreen: the GLX interposers and parallax::OffscreenWindow, which
// Debian's X11-only VTK 9.1 needs to render without a display). The demo scene is written out
// by hand here, the way a VTK programmer would: one reader or source per object, one actor
// each, the same transforms, materials, light kit, gradient background and camera as
// data/demo/demo.parallax.json. No JSON parsing, no scene graph, no reader registry.
//
//   px-bench-plain-vtk demo DATA_DIR --output X.png [--size WxH] [--timing] [--frames N]
//   px-bench-plain-vtk file MESH --output X.png [--size WxH] [--timing] [--frames N]
// --frames N renders the unchanged scene N - 1 more times and prints the median of those
// frames (steady-state-ms): llvmpipe's cost of a frame with nothing rebuilt.
//   px-bench-plain-vtk noop                      (exits at once: process start cost)
//   px-bench-plain-vtk compare A.png B.png       (pixel agreement of two renders)
#include "pxOffscreenWindow.h"

#include <vtkActor.h>
#include <vtkAlgorithm.h>
#include <vtkArrowSource.h>
#include <vtkCamera.h>
#include <vtkCylinderSource.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkLightKit.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkParametricFunctionSource.h>
#include <vtkParametricTorus.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataAlgorithm.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkSuperquadricSource.h>
#include <vtkTransform.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
using Clock = std::chrono::steady_clock;
using Vec3 = std::array<double, 3>;

double msSince(Clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/** One translate/rotate/scale step; rotations X, then Y, then Z about fixed axes. */
struct Step
{
  Vec3 T{ 0, 0, 0 };
  Vec3 R{ 0, 0, 0 };
  double S = 1.0;
};

/** world = step[0] * step[1] * ...; each step is T * Rz * Ry * Rx * S (pre-multiplied). */
vtkSmartPointer<vtkTransform> chain(const std::vector<Step>& steps)
{
  auto t = vtkSmartPointer<vtkTransform>::New();
  for (const Step& s : steps)
  {
    t->Translate(s.T.data());
    t->RotateZ(s.R[2]);
    t->RotateY(s.R[1]);
    t->RotateX(s.R[0]);
    t->Scale(s.S, s.S, s.S);
  }
  return t;
}

struct Look
{
  Vec3 Color{ 0.85, 0.85, 0.85 };
  double Opacity = 1.0;
  double Specular = 0.3;
  double SpecularPower = 30.0;
  bool Edges = false;
};

vtkSmartPointer<vtkPolyData> withNormals(vtkPolyDataAlgorithm* source, double featureAngle)
{
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(source->GetOutputPort());
  normals->SetFeatureAngle(featureAngle);
  normals->Update();
  return normals->GetOutput();
}

/** A read mesh: smooth normals with sharp edges split, winding kept (scans). */
vtkSmartPointer<vtkPolyData> meshNormals(vtkPolyData* input)
{
  if (input->GetPointData()->GetNormals() || input->GetNumberOfPolys() == 0)
  {
    return input;
  }
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(input);
  normals->SetFeatureAngle(60.0);
  normals->SetSplitting(true);
  normals->ConsistencyOff();
  normals->Update();
  return normals->GetOutput();
}

void addActor(vtkRenderer* renderer, vtkPolyData* poly, const Look& look, vtkTransform* world)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  mapper->SetScalarVisibility(false);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  if (world)
  {
    actor->SetUserMatrix(world->GetMatrix());
  }
  vtkProperty* p = actor->GetProperty();
  p->SetColor(look.Color[0], look.Color[1], look.Color[2]);
  p->SetOpacity(look.Opacity);
  p->SetSpecular(look.Specular);
  p->SetSpecularPower(look.SpecularPower);
  p->SetInterpolationToPhong();
  p->SetEdgeVisibility(look.Edges);
  p->SetEdgeColor(0.1, 0.1, 0.1);
  renderer->AddActor(actor);
}

vtkSmartPointer<vtkPolyData> sphere(double radius, int theta, int phi)
{
  vtkNew<vtkSphereSource> s;
  s->SetRadius(radius);
  s->SetThetaResolution(theta);
  s->SetPhiResolution(phi);
  return withNormals(s, 50.0);
}

vtkSmartPointer<vtkPolyData> arrow()
{
  vtkNew<vtkArrowSource> s;
  s->SetTipLength(0.35);
  s->SetTipRadius(0.1);
  s->SetShaftRadius(0.03);
  s->SetTipResolution(32);
  s->SetShaftResolution(32);
  return withNormals(s, 50.0);
}

/** data/demo/demo.parallax.json, written out by hand. */
void buildDemo(vtkRenderer* renderer, const std::string& dataDir)
{
  {
    vtkNew<vtkPlaneSource> s;
    s->SetOrigin(-3.5, -2.5, 0);
    s->SetPoint1(3.5, -2.5, 0);
    s->SetPoint2(-3.5, 2.5, 0);
    s->SetResolution(14, 10);
    Look l;
    l.Color = { 0.58, 0.61, 0.66 };
    l.Edges = true;
    l.Specular = 0.05;
    addActor(renderer, withNormals(s, 50.0), l, chain({ { { 0, -1, 0 }, { -90, 0, 0 } } }));
  }
  const Step turntable{ { 0, 0, 0 }, { 0, 215, 0 } };
  {
    vtkNew<vtkCylinderSource> s;
    s->SetRadius(0.95);
    s->SetHeight(0.25);
    s->SetResolution(96);
    Look l;
    l.Color = { 0x61 / 255.0, 0x74 / 255.0, 0x8c / 255.0 };
    l.Specular = 0.4;
    l.SpecularPower = 40;
    addActor(renderer, withNormals(s, 50.0), l, chain({ turntable, { { 0, -0.87, 0 } } }));
  }
  {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName((dataDir + "/spot.vtp").c_str());
    reader->Update();
    if (reader->GetOutput()->GetNumberOfPoints() == 0)
    {
      throw std::runtime_error(dataDir + "/spot.vtp: cannot be read");
    }
    Look l;
    l.Color = { 0.93, 0.80, 0.66 };
    l.Specular = 0.25;
    addActor(renderer, meshNormals(reader->GetOutput()), l, chain({ turntable }));
  }
  const Step orrery{ { 1.9, 0.25, -1.0 }, { 0, 0, 12 } };
  const Step orbit{ { 0, 0, 0 }, { 0, 40, 0 } };
  const Step planet{ { 0.9, 0, 0 } };
  {
    Look l;
    l.Color = { 1.0, 0.72, 0.22 };
    l.Specular = 0.6;
    addActor(renderer, sphere(0.32, 64, 32), l, chain({ orrery }));
  }
  {
    vtkNew<vtkParametricTorus> torus;
    torus->SetRingRadius(0.9);
    torus->SetCrossSectionRadius(0.012);
    vtkNew<vtkParametricFunctionSource> s;
    s->SetParametricFunction(torus);
    s->SetUResolution(64);
    s->SetVResolution(32);
    s->SetScalarModeToNone();
    Look l;
    l.Color = { 0.75, 0.78, 0.85 };
    l.Opacity = 0.6;
    addActor(
      renderer, withNormals(s, 50.0), l, chain({ orrery, orbit, { { 0, 0, 0 }, { 90, 0, 0 } } }));
  }
  {
    Look l;
    l.Color = { 0.25, 0.50, 0.95 };
    addActor(renderer, sphere(0.12, 48, 24), l, chain({ orrery, orbit, planet }));
    l.Color = { 0.8, 0.8, 0.8 };
    addActor(
      renderer, sphere(0.04, 48, 24), l, chain({ orrery, orbit, planet, { { 0.22, 0.06, 0 } } }));
  }
  {
    const Step axes{ { -2.2, -0.99, 1.3 }, { 0, 0, 0 }, 0.7 };
    vtkSmartPointer<vtkPolyData> a = arrow();
    Look l;
    l.Color = { 0.90, 0.25, 0.25 };
    addActor(renderer, a, l, chain({ axes }));
    l.Color = { 0.30, 0.80, 0.35 };
    addActor(renderer, a, l, chain({ axes, { { 0, 0, 0 }, { 0, 0, 90 } } }));
    l.Color = { 0.30, 0.45, 0.95 };
    addActor(renderer, a, l, chain({ axes, { { 0, 0, 0 }, { 0, -90, 0 } } }));
  }
  {
    vtkNew<vtkSuperquadricSource> s;
    s->SetSize(0.45);
    s->SetThetaRoundness(0.3);
    s->SetPhiRoundness(0.3);
    s->SetToroidal(false);
    s->SetThetaResolution(48);
    s->SetPhiResolution(24);
    Look l;
    l.Color = { 0.62, 0.40, 0.80 };
    l.Specular = 0.5;
    addActor(renderer, withNormals(s, 50.0), l, chain({ { { -1.9, -0.55, -1.0 }, { 0, 30, 0 } } }));
  }
  renderer->SetBackground(0.08, 0.09, 0.11);
  renderer->SetBackground2(0.36, 0.42, 0.52);
  renderer->GradientBackgroundOn();
  vtkCamera* cam = renderer->GetActiveCamera();
  cam->SetPosition(3.3, 2.1, 5.8);
  cam->SetFocalPoint(0.3, -0.2, -0.2);
  cam->SetViewUp(0, 1, 0);
  cam->SetViewAngle(30.0);
  cam->OrthogonalizeViewUp();
  renderer->ResetCameraClippingRange();
}

bool endsWith(const std::string& s, const char* suffix)
{
  const std::size_t n = std::strlen(suffix);
  return s.size() >= n && std::equal(s.end() - static_cast<std::ptrdiff_t>(n),
                            s.end(),
                            suffix,
                            [](char a, char b) { return std::tolower(a) == b; });
}

/** One data file with the default material and the default view (parallax render FILE). */
void buildFile(vtkRenderer* renderer, const std::string& path)
{
  vtkSmartPointer<vtkAlgorithm> reader;
  if (endsWith(path, ".ply"))
  {
    auto r = vtkSmartPointer<vtkPLYReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (endsWith(path, ".vtp"))
  {
    auto r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (endsWith(path, ".stl"))
  {
    auto r = vtkSmartPointer<vtkSTLReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (endsWith(path, ".obj"))
  {
    auto r = vtkSmartPointer<vtkOBJReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else
  {
    throw std::runtime_error(path + ": expected .ply, .vtp, .stl or .obj");
  }
  reader->Update();
  vtkPolyData* poly = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!poly || poly->GetNumberOfPoints() == 0)
  {
    throw std::runtime_error(path + ": cannot be read");
  }
  addActor(renderer, meshNormals(poly), Look{}, nullptr);
  renderer->SetBackground(0.10, 0.11, 0.13);
  renderer->SetBackground2(0.32, 0.36, 0.42);
  renderer->GradientBackgroundOn();
  // The default view: front, turned 30 degrees about up and raised 20 degrees, fitted.
  vtkCamera* cam = renderer->GetActiveCamera();
  cam->SetFocalPoint(0, 0, 0);
  cam->SetPosition(0, 0, 1);
  cam->SetViewUp(0, 1, 0);
  cam->Azimuth(30.0);
  cam->Elevation(20.0);
  cam->OrthogonalizeViewUp();
  renderer->ResetCamera();
  renderer->ResetCameraClippingRange();
  cam->OrthogonalizeViewUp();
  renderer->ResetCameraClippingRange();
}

/** Prints how far two same-sized PNGs are apart; exit 0 if they agree, 1 if not, 2 on error. */
int compare(const std::string& a, const std::string& b)
{
  vtkNew<vtkPNGReader> ra;
  vtkNew<vtkPNGReader> rb;
  ra->SetFileName(a.c_str());
  rb->SetFileName(b.c_str());
  ra->Update();
  rb->Update();
  vtkImageData* ia = ra->GetOutput();
  vtkImageData* ib = rb->GetOutput();
  int da[3], db[3];
  ia->GetDimensions(da);
  ib->GetDimensions(db);
  auto* pa = vtkUnsignedCharArray::SafeDownCast(ia->GetPointData()->GetScalars());
  auto* pb = vtkUnsignedCharArray::SafeDownCast(ib->GetPointData()->GetScalars());
  if (!pa || !pb || da[0] != db[0] || da[1] != db[1] || pa->GetNumberOfComponents() < 3 ||
      pb->GetNumberOfComponents() < 3)
  {
    std::cerr << "compare: " << a << " and " << b << " are not two RGB images of one size\n";
    return 2;
  }
  const vtkIdType n = pa->GetNumberOfTuples();
  vtkIdType differing = 0;
  int maxDiff = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    int d = 0;
    for (int c = 0; c < 3; ++c)
    {
      d =
        std::max(d, std::abs(int(pa->GetTypedComponent(i, c)) - int(pb->GetTypedComponent(i, c))));
    }
    maxDiff = std::max(maxDiff, d);
    differing += d > 8 ? 1 : 0;
  }
  const double percent = 100.0 * static_cast<double>(differing) / static_cast<double>(n);
  std::printf("%.3f%% of pixels differ by more than 8/255 (max difference %d)\n", percent, maxDiff);
  return percent < 0.5 ? 0 : 1;
}

int usage()
{
  std::cerr << "usage: px-bench-plain-vtk demo DATA_DIR --output X.png [--size WxH] [--timing]"
               " [--frames N]\n"
               "       px-bench-plain-vtk file MESH --output X.png [--size WxH] [--timing]"
               " [--frames N]\n"
               "       px-bench-plain-vtk noop\n"
               "       px-bench-plain-vtk compare A.png B.png\n";
  return 2;
}
} // namespace

int main(int argc, char** argv)
{
  const auto start = Clock::now();
  if (argc >= 2 && std::strcmp(argv[1], "noop") == 0)
  {
    return 0;
  }
  if (argc == 4 && std::strcmp(argv[1], "compare") == 0)
  {
    return compare(argv[2], argv[3]);
  }
  if (argc < 3 || (std::strcmp(argv[1], "demo") != 0 && std::strcmp(argv[1], "file") != 0))
  {
    return usage();
  }
  const bool demo = std::strcmp(argv[1], "demo") == 0;
  const std::string input = argv[2];
  std::string output;
  int width = 1280, height = 720;
  bool timing = false;
  int frames = 1;
  for (int i = 3; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if ((arg == "--output" || arg == "-o") && i + 1 < argc)
    {
      output = argv[++i];
    }
    else if (arg == "--size" && i + 1 < argc)
    {
      if (std::sscanf(argv[++i], "%dx%d", &width, &height) != 2 || width < 1 || height < 1)
      {
        return usage();
      }
    }
    else if (arg == "--timing")
    {
      timing = true;
    }
    else if (arg == "--frames" && i + 1 < argc)
    {
      frames = std::atoi(argv[++i]);
      if (frames < 1)
      {
        return usage();
      }
    }
    else
    {
      return usage();
    }
  }
  if (output.empty())
  {
    return usage();
  }

  try
  {
    parallax::OffscreenWindow offscreen(width, height);
    vtkGenericOpenGLRenderWindow* window = offscreen.window();
    vtkNew<vtkRenderer> renderer;
    window->AddRenderer(renderer);
    vtkNew<vtkLightKit> kit;
    kit->AddLightsToRenderer(renderer);
    if (demo)
    {
      buildDemo(renderer, input);
    }
    else
    {
      buildFile(renderer, input);
    }
    const auto frameStart = Clock::now();
    window->Render();
    const double frameMs = msSince(frameStart);
    std::vector<double> steady;
    for (int f = 1; f < frames; ++f)
    {
      const auto again = Clock::now();
      window->Render();
      steady.push_back(msSince(again));
    }

    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->ShouldRerenderOff();
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName(output.c_str());
    writer->SetInputConnection(grab->GetOutputPort());
    writer->Write();
    if (writer->GetErrorCode() != 0)
    {
      std::cerr << "px-bench-plain-vtk: " << output << ": cannot write the PNG\n";
      return 1;
    }
    window->RemoveRenderer(renderer);
    if (timing)
    {
      std::cerr << "frame-ms: " << frameMs << "\ntotal-ms: " << msSince(start) << "\n";
    }
    if (!steady.empty())
    {
      std::sort(steady.begin(), steady.end());
      const std::size_t n = steady.size();
      const double median = n % 2 ? steady[n / 2] : (steady[n / 2 - 1] + steady[n / 2]) / 2;
      std::cerr << "steady-state-ms: " << median << " (median of " << n << " frames)\n";
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << "px-bench-plain-vtk: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
