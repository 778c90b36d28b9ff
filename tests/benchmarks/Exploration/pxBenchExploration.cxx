// SPDX-License-Identifier: GPL-3.0-or-later
// px-bench-exploration: side by side in one process (docs/benchmarks/Exploration.md).
//
// Decimation of the turbine blade (199,034 triangles) to 10 %: Parallax's registry filter
// "decimate" (vtkQuadricDecimation with volume preservation, what scene files, the CLI's
// `apply decimate` and the GUI's Filters menu run) against plain vtkQuadricDecimation and
// vtkDecimatePro; counters: triangles left and the symmetric Hausdorff distance to the input
// (vtkHausdorffDistancePointSetFilter, in the blade's units and per mille of its diagonal).
//
// Slice dragging: frames per second while a z slice moves through a volume (headsq 64 x 64 x
// 93 and a generated 256^3 volume) on Mesa's llvmpipe through OSMesa: Parallax's axis slice
// (what the app and `render --slice` draw: SliceSpec::imageSlice, a vtkImageSlice with
// vtkImageResliceMapper coloured through the slice's lookup table, moved by
// SliceSpec::moveImageSlice) against plain vtkImageResliceMapper with window/level, and the
// cut quads (SliceSpec::cut, still used for oblique slices), each with and without the volume
// rendering (vtkSmartVolumeMapper, the MR preset) behind it.
#include "pxColorMapping.h"
#include "pxExplorationReaders.h"
#include "pxFilterRegistry.h"
#include "pxImageSlice.h"
#include "pxOffscreenWindow.h"
#include "pxReaderRegistry.h"
#include "pxVolumePresets.h"

#include <benchmark/benchmark.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkDecimatePro.h>
#include <vtkFieldData.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkHausdorffDistancePointSetFilter.h>
#include <vtkImageCast.h>
#include <vtkImageData.h>
#include <vtkImageProperty.h>
#include <vtkImageResliceMapper.h>
#include <vtkImageSlice.h>
#include <vtkLookupTable.h>
#include <vtkPlane.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkQuadricDecimation.h>
#include <vtkRTAnalyticSource.h>
#include <vtkRenderer.h>
#include <vtkTriangleFilter.h>
#include <vtkVolume.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <string>

namespace
{
using namespace parallax;

const std::string Shared = PARALLAX_SHARED_DATA_DIR "/datasets/";

vtkSmartPointer<vtkDataObject> readShared(const std::string& relative)
{
  static const bool registered = []
  {
    registerExplorationReaders(ReaderRegistry::instance());
    return true;
  }();
  (void)registered;
  return ReaderRegistry::instance().read(Shared + relative);
}

vtkPolyData* blade()
{
  static vtkSmartPointer<vtkPolyData> mesh;
  if (!mesh && std::filesystem::exists(Shared + "meshes/turbineblade.ply"))
  {
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputData(readShared("meshes/turbineblade.ply"));
    triangles->Update();
    mesh = vtkSmartPointer<vtkPolyData>::New();
    mesh->ShallowCopy(triangles->GetOutput());
  }
  return mesh;
}

/** Symmetric Hausdorff distance between the point sets of a and b. */
double hausdorff(vtkPolyData* a, vtkPolyData* b)
{
  vtkNew<vtkHausdorffDistancePointSetFilter> h;
  h->SetInputData(0, a);
  h->SetInputData(1, b);
  h->SetTargetDistanceMethodToPointToCell();
  h->Update();
  return h->GetOutput(0)->GetFieldData()->GetArray("HausdorffDistance")->GetTuple1(0);
}

vtkSmartPointer<vtkPolyData> decimate(int method, vtkPolyData* input)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  if (method == 0)
  {
    FilterParameters p;
    p.Numbers["reduction"] = { 0.9 };
    out->ShallowCopy(FilterRegistry::instance().apply("decimate", p, input));
  }
  else if (method == 1)
  {
    vtkNew<vtkQuadricDecimation> q;
    q->SetInputData(input);
    q->SetTargetReduction(0.9);
    q->Update();
    out->ShallowCopy(q->GetOutput());
  }
  else
  {
    vtkNew<vtkDecimatePro> d;
    d->SetInputData(input);
    d->SetTargetReduction(0.9);
    d->PreserveTopologyOff();
    d->Update();
    out->ShallowCopy(d->GetOutput());
  }
  return out;
}

void BM_Decimate(benchmark::State& state)
{
  vtkPolyData* mesh = blade();
  if (!mesh)
  {
    state.SkipWithError("turbineblade.ply not in the shared data");
    return;
  }
  static bool builtins = []
  {
    FilterRegistry::registerBuiltins(FilterRegistry::instance());
    return true;
  }();
  (void)builtins;
  const int method = static_cast<int>(state.range(0));
  vtkSmartPointer<vtkPolyData> out;
  for (auto _ : state)
  {
    out = decimate(method, mesh);
    benchmark::DoNotOptimize(out.Get());
  }
  const double diagonal = mesh->GetLength();
  const double h = hausdorff(mesh, out);
  state.counters["triangles_in"] = static_cast<double>(mesh->GetNumberOfPolys());
  state.counters["triangles_out"] = static_cast<double>(out->GetNumberOfPolys());
  state.counters["hausdorff"] = h;
  state.counters["hausdorff_permille_diag"] = 1000.0 * h / diagonal;
  static const char* names[] = { "parallax registry decimate (quadric, volume-preserving)",
    "vtkQuadricDecimation",
    "vtkDecimatePro" };
  state.SetLabel(names[method]);
}
BENCHMARK(BM_Decimate)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(3);

vtkSmartPointer<vtkImageData> volumeOf(int which)
{
  static std::map<int, vtkSmartPointer<vtkImageData>> volumes;
  auto& v = volumes[which];
  if (!v)
  {
    if (which == 0)
    {
      if (!std::filesystem::exists(Shared + "volumes/headsq/quarter.nhdr"))
      {
        return nullptr;
      }
      v = vtkImageData::SafeDownCast(readShared("volumes/headsq/quarter.nhdr"));
    }
    else
    {
      vtkNew<vtkRTAnalyticSource> source; // VTK's "wavelet", 256^3, cast to 16-bit
      source->SetWholeExtent(0, 255, 0, 255, 0, 255);
      vtkNew<vtkImageCast> cast;
      cast->SetInputConnection(source->GetOutputPort());
      cast->SetOutputScalarTypeToShort();
      cast->Update();
      v = vtkSmartPointer<vtkImageData>::New();
      v->ShallowCopy(cast->GetOutput());
      v->GetPointData()->GetScalars()->SetName("wavelet");
    }
    if (v && !v->GetPointData()->GetScalars()->GetName())
    {
      v->GetPointData()->GetScalars()->SetName("scalars");
    }
  }
  return v;
}

/** range(0): volume (0 headsq, 1 256^3); range(1): 0 ours (SliceSpec::imageSlice), 1 plain
 * vtkImageResliceMapper, 2 the cut quads (SliceSpec::cut); range(2): volume rendering behind. */
void BM_SliceDrag(benchmark::State& state)
{
  vtkSmartPointer<vtkImageData> image = volumeOf(static_cast<int>(state.range(0)));
  if (!image)
  {
    state.SkipWithError("headsq not in the shared data");
    return;
  }
  const bool ours = state.range(1) == 0;
  const bool quads = state.range(1) == 2;
  const bool withVolume = state.range(2) != 0;
  OffscreenWindow offscreen(800, 600);
  vtkGenericOpenGLRenderWindow* window = offscreen.window();
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  double bounds[6];
  image->GetBounds(bounds);
  double range[2];
  image->GetPointData()->GetScalars()->GetRange(range);
  if (withVolume)
  {
    renderer->AddVolume(TransferFunctionPreset::makeVolume(image, "mr"));
  }
  SliceSpec slice;
  slice.Axis = 2;
  vtkNew<vtkPolyDataMapper> sliceMapper;
  vtkNew<vtkActor> sliceActor;
  vtkNew<vtkImageResliceMapper> resliceMapper;
  vtkNew<vtkImageSlice> imageSlice;
  vtkNew<vtkPlane> plane;
  ColorBy grey;
  grey.Array = image->GetPointData()->GetScalars()->GetName();
  grey.Map = "grey";
  grey.Range = std::array<double, 2>{ range[0], range[1] };
  vtkSmartPointer<vtkImageSlice> oursSlice;
  if (ours)
  {
    slice.Position = 0.5 * (bounds[4] + bounds[5]);
    const ColorMapping m = ColorMapping::make(image, grey);
    oursSlice = slice.imageSlice(image, grey.Array, m.Table);
    renderer->AddViewProp(oursSlice);
  }
  else if (quads)
  {
    slice.Position = 0.5 * (bounds[4] + bounds[5]);
    vtkSmartPointer<vtkPolyData> cut = slice.cut(image);
    sliceMapper->SetInputData(cut);
    ColorMapping::apply(sliceMapper, cut, grey);
    sliceActor->SetMapper(sliceMapper);
    sliceActor->GetProperty()->LightingOff();
    renderer->AddActor(sliceActor);
  }
  else
  {
    plane->SetOrigin(0, 0, 0.5 * (bounds[4] + bounds[5]));
    plane->SetNormal(0, 0, 1);
    resliceMapper->SetInputData(image);
    resliceMapper->SetSlicePlane(plane);
    imageSlice->SetMapper(resliceMapper);
    imageSlice->GetProperty()->SetColorWindow(range[1] - range[0]);
    imageSlice->GetProperty()->SetColorLevel(0.5 * (range[0] + range[1]));
    renderer->AddViewProp(imageSlice);
  }
  renderer->ResetCamera(bounds);
  renderer->GetActiveCamera()->Elevation(30);
  renderer->GetActiveCamera()->Azimuth(30);
  renderer->ResetCameraClippingRange();
  window->Render(); // first frame (texture uploads) outside the timing
  const double lo = bounds[4], span = bounds[5] - bounds[4];
  long long frame = 0;
  for (auto _ : state)
  {
    // A drag sweeps back and forth through the middle 80 % in 50 steps.
    const int step = static_cast<int>(frame++ % 100);
    const double t = 0.1 + 0.8 * (step < 50 ? step / 50.0 : (100 - step) / 50.0);
    const double z = lo + t * span;
    if (ours)
    {
      slice.Position = z;
      slice.moveImageSlice(oursSlice);
    }
    else if (quads)
    {
      slice.Position = z;
      sliceMapper->SetInputData(slice.cut(image));
    }
    else
    {
      plane->SetOrigin(0, 0, z);
    }
    window->Render();
  }
  state.SetItemsProcessed(state.iterations()); // items/s = frames per second
  int dims[3];
  image->GetDimensions(dims);
  char label[160];
  std::snprintf(label,
    sizeof(label),
    "%dx%dx%d %s%s",
    dims[0],
    dims[1],
    dims[2],
    ours ? "parallax slice (SliceSpec::imageSlice)"
         : (quads ? "cut quads (SliceSpec::cut)" : "vtkImageResliceMapper"),
    withVolume ? " + volume" : "");
  state.SetLabel(label);
  window->RemoveRenderer(renderer);
}
BENCHMARK(BM_SliceDrag)
  ->ArgsProduct({ { 0, 1 }, { 0, 1, 2 }, { 0, 1 } })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime() // llvmpipe renders on its own threads: frames per second of the wall clock
  ->MinTime(2.0);
} // namespace

BENCHMARK_MAIN();
