// SPDX-License-Identifier: GPL-3.0-or-later
// CSG union of two offset lat-long spheres of N triangles each (N = 20k, 100k), and the CAD
// part of tests/data minus a drill cylinder (argument 1), side by side:
//  - Parallax: vtkPxBooleanFilter (vtkPolyData in and out, conversions and input checks
//    included), exact constructions (default) and --fast (Epick), with and without the
//    whole-mesh self-intersection test of the inputs;
//  - CGAL alone: corefine_and_compute_union on prebuilt Surface_meshes (copies not timed),
//    Epick and Epeck;
//  - VTK: vtkBooleanOperationPolyDataFilter and vtkLoopBooleanPolyDataFilter;
//  - stages/...: booleanOperation on one thread, the CPU time of each step as counters (ms per
//    run), for the direct paths (default) and CGAL's generic ones (ReferenceImplementation).
// Times: wall and process CPU (all threads; our filter checks the second input on a second
// thread). Counters: result triangles, closed (1/0, edges after merging coincident points), and for
// VTK the boundary and non-manifold edge counts.
#include "pxCsgTree.h"
#include "pxMeshBoolean.h"
#include "pxMeshMeasures.h"
#include "vtkPxBooleanFilter.h"

#include <vtkBooleanOperationPolyDataFilter.h>
#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCleanPolyData.h>
#include <vtkLoopBooleanPolyDataFilter.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTriangleFilter.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Surface_mesh.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

namespace
{
vtkSmartPointer<vtkPolyData> sphere(double x, double y, double z, int triangles)
{
  // vtkSphereSource gives 2 theta (phi - 1) triangles; theta = phi - 1 = sqrt(N / 2).
  const int t = static_cast<int>(std::lround(std::sqrt(triangles / 2.0)));
  vtkNew<vtkSphereSource> s;
  s->SetCenter(x, y, z);
  s->SetRadius(1.0);
  s->SetThetaResolution(t);
  s->SetPhiResolution(t + 1);
  s->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  vtkNew<vtkTriangleFilter> tri;
  tri->SetInputConnection(s->GetOutputPort());
  tri->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(tri->GetOutput());
  return out;
}

struct Inputs
{
  vtkSmartPointer<vtkPolyData> A, B;
  parallax::BooleanOperation Operation = parallax::BooleanOperation::Union;
};

/** The machined CAD part (tests/data/42400-IDGH.stl, 11,036 triangles) minus a drill. */
Inputs cad()
{
  vtkNew<vtkSTLReader> reader;
  reader->SetFileName(PARALLAX_BENCH_DATA_DIR "/42400-IDGH.stl");
  reader->Update();
  if (reader->GetOutput()->GetNumberOfPolys() == 0)
  {
    std::fprintf(stderr, "cannot read %s\n", PARALLAX_BENCH_DATA_DIR "/42400-IDGH.stl");
    std::exit(1);
  }
  auto part = vtkSmartPointer<vtkPolyData>::New();
  part->ShallowCopy(reader->GetOutput());
  double b[6];
  part->GetBounds(b);
  const double c[3] = { (b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2 };
  const double r = 0.2 * std::min(b[1] - b[0], b[3] - b[2]);
  return { part,
    parallax::makeCsgCylinder(c, r, 1.5 * (b[5] - b[4]), 64),
    parallax::BooleanOperation::Difference };
}

/** 20000, 100000: the two spheres of N triangles each; 1: the CAD part minus the drill. */
const Inputs& inputs(int triangles)
{
  if (triangles == 1)
  {
    static Inputs part = cad();
    return part;
  }
  static Inputs small{ sphere(0, 0, 0, 20000), sphere(0.5, 0.1, 0.05, 20000) };
  static Inputs large{ sphere(0, 0, 0, 100000), sphere(0.5, 0.1, 0.05, 100000) };
  return triangles <= 20000 ? small : large;
}

void setOperation(vtkPxBooleanFilter* filter, parallax::BooleanOperation op)
{
  if (op == parallax::BooleanOperation::Difference)
  {
    filter->SetOperationToDifference();
  }
  else
  {
    filter->SetOperationToUnion();
  }
}

void report(benchmark::State& state, vtkPolyData* result)
{
  const parallax::MeshMeasures m = parallax::measureMesh(result);
  state.counters["triangles"] = static_cast<double>(m.Triangles);
  state.counters["closed"] = m.closed() ? 1 : 0;
  state.counters["boundary_edges"] = static_cast<double>(m.BoundaryEdges);
  state.counters["nonmanifold_edges"] = static_cast<double>(m.NonManifoldEdges);
}

/**
 * vtkPxBooleanFilter. cold: the cache of validated inputs is emptied before every iteration
 * (the first operation on new meshes); warm: the inputs were seen before (a CSG tree's or the
 * GUI's repeated evaluation), so their conversion and checks come from the cache.
 */
void ours(benchmark::State& state, bool exact, bool inputCheck, bool warm = false)
{
  const Inputs& in = inputs(static_cast<int>(state.range(0)));
  vtkNew<vtkPxBooleanFilter> filter;
  filter->SetInputData(0, in.A);
  filter->SetInputData(1, in.B);
  setOperation(filter, in.Operation);
  filter->SetCheckSelfIntersections(inputCheck);
  filter->SetExactConstructions(exact);
  parallax::clearBooleanInputCache();
  if (warm)
  {
    filter->Update(); // fill the cache
  }
  for (auto _ : state)
  {
    if (!warm)
    {
      state.PauseTiming();
      parallax::clearBooleanInputCache();
      state.ResumeTiming();
    }
    filter->Modified();
    filter->Update();
  }
  report(state, filter->GetOutput());
}

template<class Kernel>
void cgalAlone(benchmark::State& state)
{
  using Mesh = CGAL::Surface_mesh<typename Kernel::Point_3>;
  const Inputs& in = inputs(static_cast<int>(state.range(0)));
  auto build = [](vtkPolyData* p)
  {
    Mesh m;
    for (vtkIdType i = 0; i < p->GetNumberOfPoints(); ++i)
    {
      double x[3];
      p->GetPoint(i, x);
      m.add_vertex(typename Kernel::Point_3(x[0], x[1], x[2]));
    }
    auto iter = vtk::TakeSmartPointer(p->GetPolys()->NewIterator());
    for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
    {
      vtkIdType n;
      const vtkIdType* ids;
      iter->GetCurrentCell(n, ids);
      m.add_face(typename Mesh::Vertex_index(static_cast<unsigned>(ids[0])),
        typename Mesh::Vertex_index(static_cast<unsigned>(ids[1])),
        typename Mesh::Vertex_index(static_cast<unsigned>(ids[2])));
    }
    return m;
  };
  // CGAL alone needs each point once: merge the STL's coincident points first (untimed).
  auto merged = [](vtkPolyData* p)
  {
    vtkNew<vtkCleanPolyData> clean;
    clean->SetInputData(p);
    clean->PointMergingOn();
    clean->SetTolerance(0.0);
    clean->Update();
    auto out = vtkSmartPointer<vtkPolyData>::New();
    out->ShallowCopy(clean->GetOutput());
    return out;
  };
  Mesh a0 = build(merged(in.A)), b0 = build(merged(in.B));
  for (Mesh* m : { &a0, &b0 })
  {
    // The same clean-up as our filter's (untimed here): zero-area triangles removed (the CAD
    // part's STL has some), outward orientation.
    CGAL::Polygon_mesh_processing::remove_degenerate_faces(*m);
    m->collect_garbage();
    if (!CGAL::Polygon_mesh_processing::is_outward_oriented(*m))
    {
      CGAL::Polygon_mesh_processing::reverse_face_orientations(*m);
    }
  }
  size_t faces = 0;
  bool closed = false;
  for (auto _ : state)
  {
    state.PauseTiming();
    Mesh a = a0, b = b0, out;
    state.ResumeTiming();
    if (in.Operation == parallax::BooleanOperation::Difference)
    {
      CGAL::Polygon_mesh_processing::corefine_and_compute_difference(a, b, out);
    }
    else
    {
      CGAL::Polygon_mesh_processing::corefine_and_compute_union(a, b, out);
    }
    faces = out.number_of_faces();
    closed = CGAL::is_closed(out);
  }
  state.counters["triangles"] = static_cast<double>(faces);
  state.counters["closed"] = closed ? 1 : 0;
}

void vtkBoolean(benchmark::State& state)
{
  const Inputs& in = inputs(static_cast<int>(state.range(0)));
  vtkNew<vtkBooleanOperationPolyDataFilter> filter;
  filter->SetInputData(0, in.A);
  filter->SetInputData(1, in.B);
  filter->SetOperation(in.Operation == parallax::BooleanOperation::Difference
                         ? vtkBooleanOperationPolyDataFilter::VTK_DIFFERENCE
                         : vtkBooleanOperationPolyDataFilter::VTK_UNION);
  for (auto _ : state)
  {
    filter->Modified();
    filter->Update();
  }
  report(state, filter->GetOutput());
}

void vtkLoopBoolean(benchmark::State& state)
{
  const Inputs& in = inputs(static_cast<int>(state.range(0)));
  vtkNew<vtkLoopBooleanPolyDataFilter> filter;
  filter->SetInputData(0, in.A);
  filter->SetInputData(1, in.B);
  filter->SetOperation(in.Operation == parallax::BooleanOperation::Difference
                         ? vtkLoopBooleanPolyDataFilter::VTK_DIFFERENCE
                         : vtkLoopBooleanPolyDataFilter::VTK_UNION);
  for (auto _ : state)
  {
    filter->Modified();
    filter->Update();
  }
  report(state, filter->GetOutput());
}

/**
 * booleanOperation on new inputs (cache emptied), everything on the calling thread; counters:
 * the mean CPU milliseconds of every step (BooleanResult::Stages). reference: CGAL's generic
 * routines (add_face, does_self_intersect) instead of the direct ones.
 */
void stages(benchmark::State& state, bool reference)
{
  const Inputs& in = inputs(static_cast<int>(state.range(0)));
  parallax::BooleanOptions options;
  options.Parallel = false;
  options.ReferenceImplementation = reference;
  std::map<std::string, double> ms;
  size_t triangles = 0;
  bool closed = false;
  for (auto _ : state)
  {
    state.PauseTiming();
    parallax::clearBooleanInputCache();
    state.ResumeTiming();
    const parallax::BooleanResult r = parallax::booleanOperation(in.A, in.B, in.Operation, options);
    for (const auto& stage : r.Stages)
    {
      ms[stage.Name] += 1000.0 * stage.CpuSeconds;
    }
    triangles = static_cast<size_t>(r.Triangles);
    closed = r.Closed;
  }
  for (const auto& [name, total] : ms)
  {
    state.counters[name] = benchmark::Counter(total, benchmark::Counter::kAvgIterations);
  }
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["closed"] = closed ? 1 : 0;
}

void sizes(benchmark::internal::Benchmark* b)
{
  b->Arg(20000)
    ->Arg(100000)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
}
void slowSizes(benchmark::internal::Benchmark* b)
{
  b->Arg(20000)
    ->Arg(100000)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);
}
} // namespace

BENCHMARK_CAPTURE(ours, exact_checked, true, true)->Apply(sizes);
BENCHMARK_CAPTURE(ours, exact_checked_warm, true, true, true)->Apply(sizes);
BENCHMARK_CAPTURE(ours, exact_local_check, true, false)->Apply(sizes);
BENCHMARK_CAPTURE(ours, fast_checked, false, true)->Apply(sizes);
BENCHMARK_CAPTURE(ours, fast_local_check, false, false)->Apply(sizes);
BENCHMARK_TEMPLATE(cgalAlone, CGAL::Exact_predicates_inexact_constructions_kernel)->Apply(sizes);
BENCHMARK_TEMPLATE(cgalAlone, CGAL::Exact_predicates_exact_constructions_kernel)->Apply(sizes);
BENCHMARK_CAPTURE(stages, direct, false)->Apply(sizes);
BENCHMARK_CAPTURE(stages, reference, true)->Apply(sizes);
BENCHMARK(vtkBoolean)->Apply(slowSizes);
BENCHMARK(vtkLoopBoolean)->Apply(slowSizes);

BENCHMARK_MAIN();
