// SPDX-License-Identifier: GPL-3.0-or-later
// Benchmarks of Parallax::Spatial, side by side with the peers in one run (see
// docs/benchmarks/Spatial.md). Single thread. Counters: points/s for builds, queries/s for
// searches, fragments/input for the BSP.
#include "pxBSPTree.h"
#include "pxPointOctree.h"
#include "pxRegionOctree.h"

#include <vtkCellArray.h>
#include <vtkDecimatePro.h>
#include <vtkFloatArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkOctreePointLocator.h>
#include <vtkPLYReader.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataAlgorithm.h>
#include <vtkQuadricDecimation.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkStaticPointLocator.h>
#include <vtkTriangleFilter.h>

#include <pcl/octree/octree_search.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <random>

namespace
{
constexpr double kPi = 3.14159265358979323846;
constexpr int kQueries = 20000;
constexpr double kNeighbours = 30; // expected points per radius query

/** n uniform points in the unit cube (float, as point clouds are), and query points. */
struct Cloud
{
  std::vector<float> Xyz;
  std::vector<float> Queries;
  double Radius = 0;
};

const Cloud& cloud(std::size_t n)
{
  static std::map<std::size_t, std::unique_ptr<Cloud>> cache;
  auto& c = cache[n];
  if (!c)
  {
    c = std::make_unique<Cloud>();
    std::mt19937 rng(42);
    std::uniform_real_distribution<float> u(0.f, 1.f);
    c->Xyz.resize(3 * n);
    for (float& v : c->Xyz)
    {
      v = u(rng);
    }
    std::uniform_real_distribution<float> q(0.05f, 0.95f);
    c->Queries.resize(3 * kQueries);
    for (float& v : c->Queries)
    {
      v = q(rng);
    }
    c->Radius = std::cbrt(kNeighbours / (static_cast<double>(n) * 4.0 / 3.0 * kPi));
  }
  return *c;
}

vtkSmartPointer<vtkPolyData> vtkCloud(const Cloud& c)
{
  vtkNew<vtkFloatArray> data;
  data->SetNumberOfComponents(3);
  data->SetArray(const_cast<float*>(c.Xyz.data()), static_cast<vtkIdType>(c.Xyz.size()), 1);
  vtkNew<vtkPoints> points;
  points->SetData(data);
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  return poly;
}

pcl::PointCloud<pcl::PointXYZ>::Ptr pclCloud(const Cloud& c)
{
  pcl::PointCloud<pcl::PointXYZ>::Ptr p(new pcl::PointCloud<pcl::PointXYZ>);
  p->resize(c.Xyz.size() / 3);
  for (std::size_t i = 0; i < p->size(); ++i)
  {
    (*p)[i] = pcl::PointXYZ(c.Xyz[3 * i], c.Xyz[3 * i + 1], c.Xyz[3 * i + 2]);
  }
  return p;
}

// PCL's resolution is the leaf voxel size; about 16 points per leaf.
double pclResolution(std::size_t n)
{
  return std::cbrt(16.0 / static_cast<double>(n));
}

int leafSize()
{
  const char* s = std::getenv("PX_LEAF_SIZE");
  return s ? std::atoi(s) : 32;
}

void setCounters(benchmark::State& state, double perIteration, const char* name)
{
  state.counters[name] = benchmark::Counter(
    perIteration * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// ---- builds ----------------------------------------------------------------------------------
void BuildParallax(benchmark::State& state)
{
  const auto n = static_cast<std::size_t>(state.range(0));
  const Cloud& c = cloud(n);
  for (auto _ : state)
  {
    parallax::PointOctree tree;
    tree.build(c.Xyz.data(), n, leafSize());
    benchmark::DoNotOptimize(tree.nodes().data());
  }
  setCounters(state, static_cast<double>(n), "points/s");
}

void BuildPCL(benchmark::State& state)
{
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto points = pclCloud(cloud(n));
  for (auto _ : state)
  {
    pcl::octree::OctreePointCloudSearch<pcl::PointXYZ> tree(pclResolution(n));
    tree.setInputCloud(points);
    tree.addPointsFromInputCloud();
    benchmark::DoNotOptimize(tree.getLeafCount());
  }
  setCounters(state, static_cast<double>(n), "points/s");
}

template<typename Locator>
void BuildVtk(benchmark::State& state)
{
  const auto n = static_cast<std::size_t>(state.range(0));
  auto poly = vtkCloud(cloud(n));
  for (auto _ : state)
  {
    vtkNew<Locator> locator;
    locator->SetDataSet(poly);
    locator->BuildLocator();
    benchmark::DoNotOptimize(locator.GetPointer());
  }
  setCounters(state, static_cast<double>(n), "points/s");
}

// ---- radius queries (built once, outside the timing) -----------------------------------------
void RadiusParallax(benchmark::State& state)
{
  const auto n = static_cast<std::size_t>(state.range(0));
  const Cloud& c = cloud(n);
  parallax::PointOctree tree;
  tree.build(c.Xyz.data(), n, leafSize());
  std::vector<std::uint32_t> found;
  std::size_t hits = 0;
  for (auto _ : state)
  {
    for (int q = 0; q < kQueries; ++q)
    {
      const double p[3] = { c.Queries[3 * q], c.Queries[3 * q + 1], c.Queries[3 * q + 2] };
      tree.radiusSearch(p, c.Radius, found);
      hits += found.size();
    }
  }
  setCounters(state, kQueries, "queries/s");
  state.counters["neighbours"] =
    static_cast<double>(hits) / static_cast<double>(kQueries * state.iterations());
}

void RadiusPCL(benchmark::State& state)
{
  const auto n = static_cast<std::size_t>(state.range(0));
  const Cloud& c = cloud(n);
  const auto points = pclCloud(c);
  pcl::octree::OctreePointCloudSearch<pcl::PointXYZ> tree(pclResolution(n));
  tree.setInputCloud(points);
  tree.addPointsFromInputCloud();
  pcl::Indices indices;
  std::vector<float> distances;
  std::size_t hits = 0;
  for (auto _ : state)
  {
    for (int q = 0; q < kQueries; ++q)
    {
      const pcl::PointXYZ p(c.Queries[3 * q], c.Queries[3 * q + 1], c.Queries[3 * q + 2]);
      hits += static_cast<std::size_t>(tree.radiusSearch(p, c.Radius, indices, distances));
    }
  }
  setCounters(state, kQueries, "queries/s");
  state.counters["neighbours"] =
    static_cast<double>(hits) / static_cast<double>(kQueries * state.iterations());
}

template<typename Locator>
void RadiusVtk(benchmark::State& state)
{
  const auto n = static_cast<std::size_t>(state.range(0));
  const Cloud& c = cloud(n);
  auto poly = vtkCloud(c);
  vtkNew<Locator> locator;
  locator->SetDataSet(poly);
  locator->BuildLocator();
  vtkNew<vtkIdList> ids;
  std::size_t hits = 0;
  for (auto _ : state)
  {
    for (int q = 0; q < kQueries; ++q)
    {
      const double p[3] = { c.Queries[3 * q], c.Queries[3 * q + 1], c.Queries[3 * q + 2] };
      locator->FindPointsWithinRadius(c.Radius, p, ids);
      hits += static_cast<std::size_t>(ids->GetNumberOfIds());
    }
  }
  setCounters(state, kQueries, "queries/s");
  state.counters["neighbours"] =
    static_cast<double>(hits) / static_cast<double>(kQueries * state.iterations());
}

// ---- memory bandwidth: the physical limit of the 10 M-point build ----------------------------
/** memcpy between two touched buffers; bytes/s counts what is read plus what is written. */
void MemoryCopy(benchmark::State& state)
{
  const auto bytes = static_cast<std::size_t>(state.range(0));
  std::vector<char> from(bytes, 1);
  std::vector<char> to(bytes, 2);
  for (auto _ : state)
  {
    std::memcpy(to.data(), from.data(), bytes);
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(2 * bytes) * state.iterations());
}

/** Writing a freshly allocated buffer (page faults and the kernel's zeroing included). */
void MemoryFirstTouch(benchmark::State& state)
{
  const auto bytes = static_cast<std::size_t>(state.range(0));
  for (auto _ : state)
  {
    void* p = std::malloc(bytes);
    std::memset(p, 3, bytes);
    benchmark::DoNotOptimize(p);
    benchmark::ClobberMemory();
    std::free(p);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes) * state.iterations());
}

// ---- BSP -------------------------------------------------------------------------------------
parallax::TriangleMesh meshOf(vtkPolyData* input)
{
  vtkNew<vtkTriangleFilter> tri;
  tri->SetInputData(input);
  tri->Update();
  parallax::TriangleMesh m;
  vtkPolyData* t = tri->GetOutput();
  m.Points.resize(3 * static_cast<std::size_t>(t->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < t->GetNumberOfPoints(); ++i)
  {
    t->GetPoint(i, &m.Points[3 * static_cast<std::size_t>(i)]);
  }
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  for (t->GetPolys()->InitTraversal(); t->GetPolys()->GetNextCell(npts, pts);)
  {
    m.Triangles.insert(m.Triangles.end(), { pts[0], pts[1], pts[2] });
  }
  return m;
}

/**
 * 0: a sphere of 100,000 triangles; 1: every second triangle of the turbine blade (99,517 of
 * its 199,034: the whole shape at half the density, "blade-100k", with holes between the
 * triangles); 2: the whole blade; 3 and 4: the whole blade decimated to 100,000 connected
 * triangles by vtkQuadricDecimation (3) and by vtkDecimatePro with its topology kept (4).
 */
const parallax::TriangleMesh& bspMesh(int which)
{
  static std::map<int, parallax::TriangleMesh> cache;
  auto it = cache.find(which);
  if (it != cache.end())
  {
    return it->second;
  }
  parallax::TriangleMesh m;
  if (which == 0)
  {
    vtkNew<vtkSphereSource> s;
    s->SetThetaResolution(250);
    s->SetPhiResolution(201);
    s->Update();
    m = meshOf(s->GetOutput());
  }
  else
  {
    const std::string path =
      std::string(PARALLAX_SHARED_DATA_DIR) + "/datasets/meshes/turbineblade.ply";
    if (std::filesystem::exists(path))
    {
      vtkNew<vtkPLYReader> r;
      r->SetFileName(path.c_str());
      r->Update();
      if (which >= 3)
      {
        const double reduction =
          1.0 - 100000.0 / static_cast<double>(r->GetOutput()->GetNumberOfCells());
        vtkSmartPointer<vtkPolyDataAlgorithm> decimate;
        if (which == 3)
        {
          auto quadric = vtkSmartPointer<vtkQuadricDecimation>::New();
          quadric->SetTargetReduction(reduction);
          decimate = quadric;
        }
        else
        {
          auto pro = vtkSmartPointer<vtkDecimatePro>::New();
          pro->SetTargetReduction(reduction);
          pro->PreserveTopologyOn();
          decimate = pro;
        }
        decimate->SetInputConnection(r->GetOutputPort());
        decimate->Update();
        m = meshOf(decimate->GetOutput());
        return cache.emplace(which, std::move(m)).first->second;
      }
      parallax::TriangleMesh full = meshOf(r->GetOutput());
      m.Points = full.Points;
      const std::size_t step = which == 2 ? 1 : 2;
      for (std::size_t t = 0;
           t < full.numberOfTriangles() && (which == 2 || m.numberOfTriangles() < 100000);
           t += step)
      {
        m.Triangles.insert(m.Triangles.end(),
          full.Triangles.begin() + static_cast<std::ptrdiff_t>(3 * t),
          full.Triangles.begin() + static_cast<std::ptrdiff_t>(3 * t + 3));
      }
    }
  }
  return cache.emplace(which, std::move(m)).first->second;
}

/** An experiment's override of a BSP option from the environment, if the variable is set. */
void fromEnvironment(const char* name, double& value)
{
  if (const char* s = std::getenv(name))
  {
    value = std::atof(s);
  }
}
void fromEnvironment(const char* name, int& value)
{
  if (const char* s = std::getenv(name))
  {
    value = std::atoi(s);
  }
}
void fromEnvironment(const char* name, unsigned& value)
{
  if (const char* s = std::getenv(name))
  {
    value = static_cast<unsigned>(std::atoi(s));
  }
}
void fromEnvironment(const char* name, bool& value)
{
  if (const char* s = std::getenv(name))
  {
    value = std::atoi(s) != 0;
  }
}

void BSPBuild(benchmark::State& state)
{
  const auto& mesh = bspMesh(static_cast<int>(state.range(0)));
  if (mesh.Triangles.empty())
  {
    state.SkipWithError("turbineblade.ply is not there");
    return;
  }
  parallax::BSPTree::Options options;
  options.SplitWeight = static_cast<double>(state.range(1));
  options.Candidates = static_cast<int>(state.range(2));
  // Fourth argument 0: the heuristic before the sweep planes (quantile planes, no principal
  // axes, no sample growth, no peel chains), the baseline in the same run; 1: sweep planes
  // without peel chains (the default of 2026-12-12); 2: with peel chains (no separators, the
  // default before round 3); 3: with separators as well (below 64 fragments, without splits:
  // the default of round 3); 4: separators below 128 fragments with up to one split; 5-8
  // with SeparatorSettleBelow 256 (round 4; 3 and 4 without): 5 as 4 (the default of
  // round 4), 6 as 3, 7 separators below 128 of up to two splits, 8 below 256 of up to two;
  // 0-8 without power leaves (PowerBelow 0), 9 the default since 2026-12-13 (5 with power
  // leaves below 1024 fragments). The PX_BSP_* variables below override all of them.
  if (state.range(3) == 0)
  {
    options.SweepPlanes = false;
    options.PrincipalPlanes = false;
    options.SampleGrowth = 0;
  }
  options.PeelChains = state.range(3) >= 2;
  if (state.range(3) < 9)
  {
    options.PowerBelow = 0;
  }
  if (state.range(3) < 3)
  {
    options.SeparatorBelow = 0;
  }
  else
  {
    const auto variant = state.range(3);
    options.SeparatorBelow = variant == 3 || variant == 6 ? 64 : variant == 8 ? 256 : 128;
    options.SeparatorSplits = variant == 3 || variant == 6   ? 0
                              : variant == 7 || variant == 8 ? 2
                                                             : 1;
    options.SeparatorSettleBelow = variant >= 5 ? 256 : 0;
  }
  fromEnvironment("PX_BSP_WEIGHT", options.SplitWeight);
  fromEnvironment("PX_BSP_SEED", options.Seed);
  fromEnvironment("PX_BSP_CANDIDATES", options.Candidates);
  fromEnvironment("PX_BSP_SAMPLE", options.ScoreSample);
  fromEnvironment("PX_BSP_GROWTH", options.SampleGrowth);
  fromEnvironment("PX_BSP_CANDIDATE_GROWTH", options.CandidateGrowth);
  fromEnvironment("PX_BSP_FREE_PLANES", options.FreePlanes);
  fromEnvironment("PX_BSP_EXHAUSTIVE", options.ExhaustiveBelow);
  fromEnvironment("PX_BSP_CLUSTER", options.ClusterBelow);
  fromEnvironment("PX_BSP_PRINCIPAL", options.PrincipalPlanes);
  fromEnvironment("PX_BSP_SEPARATOR", options.SeparatorBelow);
  fromEnvironment("PX_BSP_SEPARATOR_SPLITS", options.SeparatorSplits);
  fromEnvironment("PX_BSP_SEPARATOR_SETTLE", options.SeparatorSettleBelow);
  fromEnvironment("PX_BSP_SEPARATOR_BIAS", options.SeparatorFreeBias);
  fromEnvironment("PX_BSP_TOLERANCE", options.Tolerance);
  fromEnvironment("PX_BSP_POWER", options.PowerBelow);
  fromEnvironment("PX_BSP_POWER_REACH", options.PowerReach);
  fromEnvironment("PX_BSP_POWER_WEIGHTS", options.PowerWeightSweeps);
  fromEnvironment("PX_BSP_POWER_WEIGHT_BOUND", options.PowerWeightBound);
  fromEnvironment("PX_BSP_POWER_WEIGHT_RING", options.PowerWeightRing);
  parallax::BSPTree tree;
  for (auto _ : state)
  {
    tree.build(mesh, options);
    benchmark::DoNotOptimize(tree.nodes().data());
  }
  if (std::getenv("PX_BSP_VERIFY"))
  {
    // The power cell property of every power leaf from the stored keys (O(m^2) per leaf):
    // key_b(v) >= key_a(v) at every vertex v of fragment b, for every other fragment a of the
    // leaf, up to the slack the build admits (2 tolerance r0, here with the largest r0) and
    // rounding: the worst shortfall as a share of that, and the violations.
    double diagonal2 = 0;
    double lo[3] = { 1e300, 1e300, 1e300 };
    double hi[3] = { -1e300, -1e300, -1e300 };
    for (std::size_t i = 0; i < mesh.Points.size(); ++i)
    {
      lo[i % 3] = std::min(lo[i % 3], mesh.Points[i]);
      hi[i % 3] = std::max(hi[i % 3], mesh.Points[i]);
    }
    for (int a = 0; a < 3; ++a)
    {
      diagonal2 += (hi[a] - lo[a]) * (hi[a] - lo[a]);
    }
    const double tol = options.Tolerance * std::sqrt(diagonal2);
    auto key = [](const std::array<double, 4>& k, const std::array<double, 3>& v)
    { return k[0] * v[0] + k[1] * v[1] + k[2] * v[2] + k[3]; };
    double worst = 0;
    std::size_t tests = 0;
    std::size_t violations = 0;
    // The circumradius of every input triangle (the slack of its fragments' constraints).
    std::vector<double> circumradius(mesh.numberOfTriangles(), 0.0);
    for (std::size_t t = 0; t < mesh.numberOfTriangles(); ++t)
    {
      double e[3];
      for (std::size_t c = 0; c < 3; ++c)
      {
        const auto i = static_cast<std::size_t>(mesh.Triangles[3 * t + c]);
        const auto j = static_cast<std::size_t>(mesh.Triangles[3 * t + (c + 1) % 3]);
        double d2 = 0;
        for (std::size_t a = 0; a < 3; ++a)
        {
          d2 += (mesh.Points[3 * i + a] - mesh.Points[3 * j + a]) *
                (mesh.Points[3 * i + a] - mesh.Points[3 * j + a]);
        }
        e[c] = std::sqrt(d2);
      }
      const double half = 0.5 * (e[0] + e[1] + e[2]);
      const double area =
        std::sqrt(std::max(0.0, half * (half - e[0]) * (half - e[1]) * (half - e[2])));
      circumradius[t] = area > 0 ? e[0] * e[1] * e[2] / (4 * area) : 0;
    }
    for (const auto& node : tree.nodes())
    {
      if (!node.Sorted)
      {
        continue;
      }
      for (std::uint32_t b = node.First; b < node.First + node.Count; ++b)
      {
        const auto& fb = tree.fragments()[tree.nodeFragments()[b]];
        for (std::uint32_t k = 0; k < fb.Count; ++k)
        {
          const auto& v = tree.vertices()[fb.First + k];
          const double own = key(tree.clusterPlanes()[b], v);
          for (std::uint32_t a = node.First; a < node.First + node.Count; ++a)
          {
            if (a == b)
            {
              continue;
            }
            const double r0 = circumradius[static_cast<std::size_t>(
              tree.fragments()[tree.nodeFragments()[a]].Source)];
            const double other = key(tree.clusterPlanes()[a], v);
            const double allowed =
              2 * 1.01 * tol * r0 +
              1e-12 * (std::abs(own) + std::abs(other) + v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
            ++tests;
            if (own < other)
            {
              worst = std::max(worst, (other - own) / allowed);
              violations += other - own > allowed;
            }
          }
        }
      }
    }
    std::fprintf(stderr,
      "verify: %zu vertex tests in %zu power leaves, %zu violations, worst %g of the slack\n",
      tests,
      tree.numberOfPowerLeaves(),
      violations,
      worst);
  }
  state.counters["triangles"] = static_cast<double>(mesh.numberOfTriangles());
  state.counters["fragments/input"] = static_cast<double>(tree.nodeFragments().size()) /
                                      static_cast<double>(mesh.numberOfTriangles());
  state.counters["depth"] = tree.depth();
  state.counters["nodes"] = static_cast<double>(tree.nodes().size());
  state.counters["cluster_fragments/input"] = static_cast<double>(tree.numberOfClusterFragments()) /
                                              static_cast<double>(mesh.numberOfTriangles());
  state.counters["power_fragments/input"] = static_cast<double>(tree.numberOfPowerFragments()) /
                                            static_cast<double>(mesh.numberOfTriangles());
  state.counters["power_leaves"] = static_cast<double>(tree.numberOfPowerLeaves());
  state.counters["weight_ms"] = 1e3 * tree.weightSeconds();
  state.counters["local_feasible_before"] =
    static_cast<double>(tree.numberOfLocallyFeasible(false)) /
    static_cast<double>(mesh.numberOfTriangles());
  state.counters["local_feasible_after"] = static_cast<double>(tree.numberOfLocallyFeasible(true)) /
                                           static_cast<double>(mesh.numberOfTriangles());
}

void BSPTraversal(benchmark::State& state)
{
  const auto& mesh = bspMesh(static_cast<int>(state.range(0)));
  if (mesh.Triangles.empty())
  {
    state.SkipWithError("turbineblade.ply is not there");
    return;
  }
  // Second argument 1: the default tree (power leaves); 0: without power leaves (PowerBelow 0,
  // the tree of round 4), the baseline in the same run.
  parallax::BSPTree::Options options;
  if (state.range(1) == 0)
  {
    options.PowerBelow = 0;
  }
  parallax::BSPTree tree;
  tree.build(mesh, options);
  std::vector<std::uint32_t> order;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-5, 5);
  for (auto _ : state)
  {
    const double eye[3] = { u(rng), u(rng), u(rng) };
    tree.backToFront(eye, order);
    benchmark::DoNotOptimize(order.data());
  }
  state.counters["fragments"] = static_cast<double>(order.size());
}

// ---- region octree of a 1 M-triangle closed mesh ---------------------------------------------
void RegionOctreeMesh(benchmark::State& state)
{
  static parallax::TriangleMesh mesh;
  if (mesh.Triangles.empty())
  {
    vtkNew<vtkSphereSource> s;
    s->SetThetaResolution(1000);
    s->SetPhiResolution(502);
    s->Update();
    mesh = meshOf(s->GetOutput());
  }
  const int depth = static_cast<int>(state.range(0));
  double partial = 0;
  for (auto _ : state)
  {
    parallax::MeshRegionClassifier classifier(mesh, "sphere");
    parallax::RegionOctree tree;
    const double b[6] = { -0.5, 0.5, -0.5, 0.5, -0.5, 0.5 };
    tree.build(parallax::cubicDomain(b, 0.02), depth, classifier);
    partial = static_cast<double>(tree.statistics().PartialLeaves);
  }
  state.counters["triangles"] = static_cast<double>(mesh.numberOfTriangles());
  state.counters["partial_leaves"] = partial;
}
} // namespace

int main(int argc, char** argv)
{
  // Single thread for everyone: VTK's locators would otherwise use vtkSMPTools' threads, whose
  // time the CPU-time counters do not see.
  vtkSMPTools::Initialize(1);
  benchmark::AddCustomContext("vtk_smp_backend", vtkSMPTools::GetBackend());
  benchmark::AddCustomContext(
    "vtk_smp_threads", std::to_string(vtkSMPTools::GetEstimatedNumberOfThreads()));
  for (long n : { 1000000L, 10000000L })
  {
    benchmark::RegisterBenchmark("PointBuild/parallax", BuildParallax)
      ->Arg(n)
      ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("PointBuild/pcl", BuildPCL)->Arg(n)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(
      "PointBuild/vtkOctreePointLocator", BuildVtk<vtkOctreePointLocator>)
      ->Arg(n)
      ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(
      "PointBuild/vtkStaticPointLocator", BuildVtk<vtkStaticPointLocator>)
      ->Arg(n)
      ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("PointRadius/parallax", RadiusParallax)
      ->Arg(n)
      ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("PointRadius/pcl", RadiusPCL)
      ->Arg(n)
      ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(
      "PointRadius/vtkOctreePointLocator", RadiusVtk<vtkOctreePointLocator>)
      ->Arg(n)
      ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(
      "PointRadius/vtkStaticPointLocator", RadiusVtk<vtkStaticPointLocator>)
      ->Arg(n)
      ->Unit(benchmark::kMillisecond);
  }
  // 10 M float points: 120 MB.
  benchmark::RegisterBenchmark("Memory/memcpy", MemoryCopy)
    ->Arg(120000000)
    ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("Memory/first_touch", MemoryFirstTouch)
    ->Arg(120000000)
    ->Unit(benchmark::kMillisecond);
  for (int mesh : { 0, 1, 2, 3, 4 })
  {
    // Arguments: mesh, split weight, candidates, heuristic (0 quantile planes, 1 sweep planes,
    // 2 sweep planes and peel chains, 3 with separators below 64 fragments as well, 4 with
    // separators below 128 of up to one split, 5-9 see BSPBuild); 12/12/9 the default (power
    // leaves), 12/12/5 the default of round 4, 12/12/3 the one of round 3, 12/12/2 the one
    // before, 12/8/1 the default of 2026-12-12, 8/8/0 the one before.
    for (const std::vector<std::int64_t>& args : { std::vector<std::int64_t>{ mesh, 12, 12, 9 },
           { mesh, 12, 12, 3 },
           { mesh, 12, 12, 4 },
           { mesh, 12, 12, 5 },
           { mesh, 12, 12, 6 },
           { mesh, 12, 12, 7 },
           { mesh, 12, 12, 8 },
           { mesh, 12, 8, 3 },
           { mesh, 12, 12, 2 },
           { mesh, 12, 8, 1 },
           { mesh, 8, 8, 0 },
           { mesh, 12, 8, 2 },
           { mesh, 12, 12, 1 },
           { mesh, 10, 16, 2 } })
    {
      benchmark::RegisterBenchmark("BSPBuild", BSPBuild)->Args(args)->Unit(benchmark::kMillisecond);
    }
    for (int power : { 1, 0 })
    {
      benchmark::RegisterBenchmark("BSPTraversal", BSPTraversal)
        ->Args({ mesh, power })
        ->Unit(benchmark::kMillisecond);
    }
  }
  benchmark::RegisterBenchmark("RegionOctreeMesh", RegionOctreeMesh)
    ->Arg(8)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
