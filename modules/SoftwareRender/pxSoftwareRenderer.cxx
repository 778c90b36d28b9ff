// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxSoftwareRenderer.h"

#include "pxBackfaceCuller.h"
#include "pxError.h"
#include "pxFrameBuffer.h"
#include "pxMeshTopology.h"
#include "pxMeshTopologyCache.h"
#include "pxPerspectiveProjection.h"
#include "pxPolygonClipper.h"
#include "pxPolygonRasterizer.h"
#include "pxReporter.h"
#include "pxScene.h"
#include "pxSeedTransform.h"
#include "pxShadingSettings.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <exception>
#include <iterator>
#include <mutex>
#include <thread>
#include <utility>

namespace parallax
{
namespace
{
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b)
{
  return std::chrono::duration<double>(b - a).count();
}

/** CPU seconds of the calling thread. */
double threadCpu()
{
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/**
 * CPU time of the parallel sections of one render: per section the parts' thread CPU times
 * (part 0 runs on the calling thread).
 */
struct CpuLedger
{
  double Sum = 0.0;     // all parts of all sections
  double Longest = 0.0; // per section the longest part, summed
  double OnMain = 0.0;  // per section part 0 (already in the main thread's clock), summed
  std::mutex Lock;
  void add(const std::vector<double>& parts)
  {
    std::lock_guard<std::mutex> guard(this->Lock);
    double longest = 0.0;
    for (double p : parts)
    {
      this->Sum += p;
      longest = std::max(longest, p);
    }
    this->Longest += longest;
    this->OnMain += parts.empty() ? 0.0 : parts[0];
  }
};

CpuLedger*& currentLedger()
{
  static thread_local CpuLedger* ledger = nullptr;
  return ledger;
}

inline double dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

inline Vec3 unit(const Vec3& v)
{
  const double l = std::sqrt(dot(v, v));
  return l > 0 ? Vec3{ v[0] / l, v[1] / l, v[2] / l } : Vec3{ 0, 0, 0 };
}

inline Vec3 neg(const Vec3& v)
{
  return { -v[0], -v[1], -v[2] };
}

Color3 clamp01(const Color3& c)
{
  return { std::clamp(c[0], 0.0, 1.0), std::clamp(c[1], 0.0, 1.0), std::clamp(c[2], 0.0, 1.0) };
}

/** Run f(begin, end, part) over `parts` contiguous parts of [0, count), in threads. */
template<typename F>
void parallelParts(int parts, std::size_t count, F&& f)
{
  auto range = [&](int p) -> std::pair<std::size_t, std::size_t>
  {
    return { count * static_cast<std::size_t>(p) / static_cast<std::size_t>(parts),
      count * static_cast<std::size_t>(p + 1) / static_cast<std::size_t>(parts) };
  };
  if (parts <= 1)
  {
    f(std::size_t{ 0 }, count, 0);
    return;
  }
  CpuLedger* ledger = currentLedger();
  std::vector<double> cpu(static_cast<std::size_t>(parts), 0.0);
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(parts));
  std::vector<std::thread> workers;
  for (int p = 1; p < parts; ++p)
  {
    workers.emplace_back(
      [&, p]()
      {
        const double c0 = threadCpu();
        try
        {
          const auto r = range(p);
          f(r.first, r.second, p);
        }
        catch (...)
        {
          errors[static_cast<std::size_t>(p)] = std::current_exception();
        }
        cpu[static_cast<std::size_t>(p)] = threadCpu() - c0;
      });
  }
  const double c0 = threadCpu();
  try
  {
    const auto r = range(0);
    f(r.first, r.second, 0);
  }
  catch (...)
  {
    errors[0] = std::current_exception();
  }
  cpu[0] = threadCpu() - c0;
  for (std::thread& t : workers)
  {
    t.join();
  }
  if (ledger)
  {
    ledger->add(cpu);
  }
  for (const auto& e : errors)
  {
    if (e)
    {
      std::rethrow_exception(e);
    }
  }
}

/** VTK's default lookup table: hue 0 (red) at the minimum to 2/3 (blue) at the maximum. */
Color3 hueRamp(double t)
{
  const double h = std::clamp(t, 0.0, 1.0) * (2.0 / 3.0) * 6.0;
  const int i = std::min(static_cast<int>(h), 5);
  const double f = h - i;
  switch (i)
  {
    case 0:
      return { 1, f, 0 };
    case 1:
      return { 1 - f, 1, 0 };
    case 2:
      return { 0, 1, f };
    case 3:
      return { 0, 1 - f, 1 };
    case 4:
      return { f, 0, 1 };
    default:
      return { 1, 0, 1 - f };
  }
}

/**
 * Storage for one value per vertex that is not initialised on allocation (the vertex stage's
 * threads write every element) and keeps its memory for the next frame (Workspace).
 */
template<typename T>
class VertexArray
{
public:
  void allocate(std::size_t n)
  {
    if (n > this->Capacity)
    {
      this->Data.reset(new T[n]);
      this->Capacity = n;
    }
    this->Size = n;
  }
  /** Empty; the memory is kept. */
  void reset() { this->Size = 0; }
  bool empty() const { return this->Size == 0; }
  std::size_t size() const { return this->Size; }
  std::size_t bytes() const { return this->Capacity * sizeof(T); }
  T& operator[](std::size_t i) { return this->Data[i]; }
  const T& operator[](std::size_t i) const { return this->Data[i]; }

private:
  std::unique_ptr<T[]> Data;
  std::size_t Size = 0;
  std::size_t Capacity = 0;
};

/** The raw values of a float or double array with 3 components, for the vertex stage. */
struct Raw3
{
  const float* F = nullptr;
  const double* D = nullptr;
  vtkDataArray* Array = nullptr;

  explicit Raw3(vtkDataArray* a = nullptr)
    : Array(a)
  {
    if (a && a->GetNumberOfComponents() == 3)
    {
      if (auto* f = vtkFloatArray::SafeDownCast(a))
      {
        this->F = f->GetPointer(0);
      }
      else if (auto* d = vtkDoubleArray::SafeDownCast(a))
      {
        this->D = d->GetPointer(0);
      }
    }
  }
  /** The same values as vtkDataArray::GetTuple (float widened to double). */
  void get(std::size_t i, double out[3]) const
  {
    if (this->F)
    {
      const float* p = this->F + 3 * i;
      out[0] = p[0];
      out[1] = p[1];
      out[2] = p[2];
    }
    else if (this->D)
    {
      const double* p = this->D + 3 * i;
      out[0] = p[0];
      out[1] = p[1];
      out[2] = p[2];
    }
    else
    {
      this->Array->GetTuple(static_cast<vtkIdType>(i), out);
    }
  }
};

/** A mesh after stage 1: everything per vertex, in view and clip coordinates. */
struct PreparedMesh
{
  const SoftwareMesh* Source = nullptr;
  std::shared_ptr<const MeshTopology> Topology; // triangles, lines, points (flat arrays)
  std::size_t VertexCount = 0;
  std::size_t FirstVertex = 0; // over all meshes, for the vertex stage's partition
  VertexArray<Vec3> Position;  // view coordinates
  VertexArray<Vec4> Clip;
  VertexArray<Vec3> Normal;  // view coordinates, unit; empty: use face normals
  VertexArray<Color3> Color; // base colour per vertex; empty: the material colour
  VertexArray<Color3> Lit;   // Gouraud: lit colour per vertex (front side)
  // Inputs of the vertex stage.
  SeedTransform ModelView;
  SeedTransform NormalMatrix;
  Raw3 Points;
  Raw3 Normals;
  vtkDataArray* RgbScalars = nullptr; // 8-bit RGB(A) colours read per vertex
  Color3 LineColor{ 0, 0, 0 };
  bool LinesUseVertexColors = false;
  PhongReflection::Coefficients K;
  const PhongReflection* Lighting = nullptr; // R.V or N.H, as the mesh asks
  std::vector<Vec4> UserPlanes;              // clipping planes in clip coordinates
  std::size_t FirstTriangle = 0;             // global index of its first triangle

  const std::vector<std::array<int, 3>>& triangles() const
  {
    static const std::vector<std::array<int, 3>> none;
    return this->Topology ? this->Topology->Triangles : none;
  }
  /** Back to the defaults, keeping the per-vertex memory. */
  void reset()
  {
    this->Source = nullptr;
    this->Topology.reset();
    this->VertexCount = this->FirstVertex = this->FirstTriangle = 0;
    for (VertexArray<Vec3>* a : { &this->Position, &this->Normal, &this->Color, &this->Lit })
    {
      a->reset();
    }
    this->Clip.reset();
    this->ModelView = this->NormalMatrix = SeedTransform();
    this->Points = this->Normals = Raw3();
    this->RgbScalars = nullptr;
    this->LineColor = { 0, 0, 0 };
    this->LinesUseVertexColors = false;
    this->K = PhongReflection::Coefficients();
    this->Lighting = nullptr;
    this->UserPlanes.clear();
  }
  std::size_t bytes() const
  {
    return this->Position.bytes() + this->Clip.bytes() + this->Normal.bytes() +
           this->Color.bytes() + this->Lit.bytes();
  }
};

/**
 * A polygon after stages 2-4, ready for scan conversion: its corners are Count consecutive
 * entries from First of its part's vertex and window pools.
 */
struct ScreenPolygon
{
  std::size_t First = 0;
  std::size_t Count = 0;
  PolygonRasterizer::Style Style;
  int FirstRow = 0;
  int LastRow = -1;
  double SortDepth = 0; // view z of the centroid (translucent sort)
};

struct ScreenLine
{
  WindowPoint A, B;
  Color3 ColorA, ColorB;
};

struct ScreenPoint
{
  WindowPoint P;
  Color3 Color;
  int Size;
};

/** The output of stages 2-4 for one part (a range of triangles); the parts stay separate. */
struct GeometryOutput
{
  std::vector<ClipVertex> Vertices; // corners of all polygons of this part
  std::vector<WindowPoint> Window;  // their window coordinates
  std::vector<ScreenPolygon> Opaque;
  std::vector<ScreenPolygon> Translucent;
  std::vector<ScreenLine> Lines;
  std::vector<ScreenPoint> Points;
  SoftwareStatistics Stats;

  /** Empty, keeping the memory. */
  void clear()
  {
    this->Vertices.clear();
    this->Window.clear();
    this->Opaque.clear();
    this->Translucent.clear();
    this->Lines.clear();
    this->Points.clear();
    this->Stats = SoftwareStatistics();
  }
  std::size_t bytes() const
  {
    return this->Vertices.capacity() * sizeof(ClipVertex) +
           this->Window.capacity() * sizeof(WindowPoint) +
           (this->Opaque.capacity() + this->Translucent.capacity()) * sizeof(ScreenPolygon) +
           this->Lines.capacity() * sizeof(ScreenLine) +
           this->Points.capacity() * sizeof(ScreenPoint);
  }
};

/**
 * The memory of one render -- per-vertex arrays, the polygon pools of stages 2-4, the frame
 * buffer -- kept for the next render, so that repeated frames neither fault fresh pages in nor
 * return them to the system (at 1280 x 720 the colour and depth buffers alone are 15 MB).
 * Each render leases one (renders on several threads at once each get their own).
 */
struct Workspace
{
  std::vector<PreparedMesh> Prepared;
  std::vector<GeometryOutput> Parts;
  GeometryOutput Extras;
  std::unique_ptr<FrameBuffer> Target;
  /**
   * The pixels of the last image handed out. Reused for the next image only when nothing
   * else holds them any more (reference count 1: the caller has released that frame's image).
   */
  vtkSmartPointer<vtkUnsignedCharArray> Pixels;

  std::size_t bytes() const
  {
    std::size_t n = this->Extras.bytes();
    for (const PreparedMesh& m : this->Prepared)
    {
      n += m.bytes();
    }
    for (const GeometryOutput& g : this->Parts)
    {
      n += g.bytes();
    }
    if (this->Target)
    {
      n += static_cast<std::size_t>(this->Target->width()) *
           static_cast<std::size_t>(this->Target->height()) * 20;
    }
    return n;
  }
};

/** Takes a Workspace from the free list (or a new one) and gives it back at the end. */
class WorkspaceLease
{
public:
  WorkspaceLease()
  {
    {
      std::lock_guard<std::mutex> guard(lock());
      if (!pool().empty())
      {
        this->Space = std::move(pool().back());
        pool().pop_back();
      }
    }
    if (!this->Space)
    {
      this->Space = std::make_unique<Workspace>();
    }
  }
  ~WorkspaceLease()
  {
    // Keep at most a few, and none that holds much (a huge mesh's arrays are freed).
    constexpr std::size_t MaxBytes = std::size_t{ 96 } << 20;
    if (this->Space->bytes() > MaxBytes)
    {
      return;
    }
    std::lock_guard<std::mutex> guard(lock());
    if (pool().size() < 2)
    {
      pool().push_back(std::move(this->Space));
    }
  }
  WorkspaceLease(const WorkspaceLease&) = delete;
  WorkspaceLease& operator=(const WorkspaceLease&) = delete;
  Workspace& operator*() { return *this->Space; }

private:
  static std::mutex& lock()
  {
    static std::mutex m;
    return m;
  }
  static std::vector<std::unique_ptr<Workspace>>& pool()
  {
    static std::vector<std::unique_ptr<Workspace>> p;
    return p;
  }
  std::unique_ptr<Workspace> Space;
};

void rowRange(ScreenPolygon& p, const WindowPoint* w)
{
  double lo = w[0].Y, hi = w[0].Y;
  for (std::size_t k = 0; k < p.Count; ++k)
  {
    lo = std::min(lo, w[k].Y);
    hi = std::max(hi, w[k].Y);
  }
  p.FirstRow = static_cast<int>(std::ceil(lo - 0.5));
  p.LastRow = static_cast<int>(std::ceil(hi - 0.5)) - 1;
}

/**
 * Stage 1a for one mesh, on the calling thread: the material, the user planes in clip space,
 * the topology (from the cache or built: `topology`), the matrices, and the per-vertex
 * storage, which stage 1b (vertexStage) fills.
 */
void setUp(PreparedMesh& m,
  const SoftwareMesh& mesh,
  const SeedTransform& view,
  const PhongReflection& lighting,
  const Transform& worldToClip,
  const SoftwareOptions& options,
  std::shared_ptr<const MeshTopology> topology)
{
  m.reset();
  m.Source = &mesh;
  m.Lighting = &lighting;
  vtkPolyData* poly = mesh.Surface;
  const Material& look = mesh.Look;
  // Unset coefficients: vtkProperty's defaults (ambient 0, diffuse 1) and the Material's.
  m.K = mesh.Shading.coefficients(look);
  for (const std::vector<ClipPlane>* planes : { &options.ClipPlanes, &mesh.ClipPlanes })
  {
    for (const ClipPlane& p : *planes)
    {
      if (p.Enabled)
      {
        m.UserPlanes.push_back(p.inClipSpace(worldToClip));
      }
    }
  }
  // Edges of surface_with_edges are dark (SceneRenderer's edge colour); wireframe lines and
  // lines cells take the surface's colours, lit at the vertices when there are normals.
  m.LinesUseVertexColors = look.Style != Representation::SurfaceWithEdges;
  m.LineColor = { 0.1, 0.1, 0.1 };
  vtkPoints* points = poly ? poly->GetPoints() : nullptr;
  if (!points || points->GetNumberOfPoints() == 0)
  {
    return;
  }
  m.Topology = std::move(topology);
  const vtkIdType np = points->GetNumberOfPoints();
  const std::size_t n = static_cast<std::size_t>(np);
  m.VertexCount = n;
  // P . M_world . M_view: the seed's chain, applied to row vectors.
  m.ModelView = SeedTransform::fromTransform(mesh.World).then(view);
  m.NormalMatrix = m.ModelView.normalMatrix();
  m.Points = Raw3(points->GetData());
  m.Position.allocate(n);
  m.Clip.allocate(n);
  vtkDataArray* normals = poly->GetPointData()->GetNormals();
  // Normals that are not one 3-vector per point are ignored (face normals are used instead).
  if (normals && normals->GetNumberOfComponents() == 3 && normals->GetNumberOfTuples() == np)
  {
    m.Normals = Raw3(normals);
    m.Normal.allocate(n);
  }
  vtkDataArray* scalars = poly->GetPointData()->GetScalars();
  if (look.ScalarColoring && scalars && scalars->GetNumberOfTuples() == np)
  {
    m.Color.allocate(n);
    const int nc = scalars->GetNumberOfComponents();
    if (scalars->GetDataType() == VTK_UNSIGNED_CHAR && nc >= 3)
    {
      m.RgbScalars = scalars; // read per vertex in stage 1b
    }
    else
    {
      // The first component, or the magnitude of several, over its range (as SceneRenderer
      // sets the mapper's scalar range).
      std::vector<double> value(n);
      double lo = HUGE_VAL, hi = -HUGE_VAL;
      for (vtkIdType i = 0; i < np; ++i)
      {
        double v = 0;
        if (nc == 1)
        {
          v = scalars->GetComponent(i, 0);
        }
        else
        {
          for (int c = 0; c < nc; ++c)
          {
            v += scalars->GetComponent(i, c) * scalars->GetComponent(i, c);
          }
          v = std::sqrt(v);
        }
        value[static_cast<std::size_t>(i)] = v;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
      const double span = hi > lo ? hi - lo : 1.0;
      for (std::size_t i = 0; i < n; ++i)
      {
        m.Color[i] = hueRamp((value[i] - lo) / span);
      }
    }
  }
  if (options.Shading == ShadingModel::Gouraud && !m.Normal.empty())
  {
    m.Lit.allocate(n);
  }
}

/**
 * Stage 1b for vertices [b, e) of one mesh: to view and clip space (row vectors), normals,
 * 8-bit colours and, for Gouraud, the lit colour. Only reads the VTK arrays (raw pointers or
 * GetTuple/GetComponent into local storage, which are thread-safe) and writes its own
 * elements, so disjoint ranges run on the threads at once.
 */
void vertexStage(PreparedMesh& m, const SeedTransform& projection, std::size_t b, std::size_t e)
{
  const bool hasNormals = !m.Normal.empty();
  const Color3& materialColor = m.Source->Look.Color;
  for (std::size_t k = b; k < e; ++k)
  {
    double p[3];
    m.Points.get(k, p);
    const Vec4 v = m.ModelView.apply({ p[0], p[1], p[2], 1.0 });
    const Vec3 position{ v[0] / v[3], v[1] / v[3], v[2] / v[3] };
    m.Position[k] = position;
    m.Clip[k] = projection.apply({ position[0], position[1], position[2], 1.0 });
    if (hasNormals)
    {
      double n[3];
      m.Normals.get(k, n);
      m.Normal[k] = unit(m.NormalMatrix.applyDirection({ n[0], n[1], n[2] }));
    }
    if (m.RgbScalars)
    {
      const vtkIdType i = static_cast<vtkIdType>(k);
      m.Color[k] = { m.RgbScalars->GetComponent(i, 0) / 255.0,
        m.RgbScalars->GetComponent(i, 1) / 255.0,
        m.RgbScalars->GetComponent(i, 2) / 255.0 };
    }
    if (!m.Lit.empty())
    {
      const Color3& base = m.Color.empty() ? materialColor : m.Color[k];
      m.Lit[k] = clamp01(m.Lighting->shade(m.Position[k], m.Normal[k], m.K, base));
    }
  }
}

/** Append polygon corners to a part's pools with their window coordinates. */
void appendPolygon(GeometryOutput& out,
  const ClipVertex* corners,
  std::size_t count,
  ScreenPolygon& sp,
  const SoftwareCamera& camera)
{
  sp.First = out.Vertices.size();
  sp.Count = count;
  for (std::size_t k = 0; k < count; ++k)
  {
    out.Vertices.push_back(corners[k]);
    // Stage 3: division by w and the viewport.
    out.Window.push_back(
      PerspectiveProjection::toWindow(corners[k].Clip, camera.Width, camera.Height));
  }
  rowRange(sp, out.Window.data() + sp.First);
}

/** Stages 2-4 for triangles [begin, end) of the global numbering. */
void processTriangles(const std::vector<PreparedMesh>& meshes,
  std::size_t begin,
  std::size_t end,
  const Vec3& eye,
  const SoftwareCamera& camera,
  const SoftwareOptions& options,
  GeometryOutput& out)
{
  // The mesh that holds triangle `begin`.
  std::size_t mi = 0;
  while (mi + 1 < meshes.size() && meshes[mi + 1].FirstTriangle <= begin)
  {
    ++mi;
  }
  // About half the triangles of closed meshes survive culling.
  out.Vertices.reserve(3 * (end - begin) / 2 + 16);
  out.Window.reserve(3 * (end - begin) / 2 + 16);
  out.Opaque.reserve((end - begin) / 2 + 16);
  std::vector<ClipVertex> clipped; // scratch for Sutherland-Hodgman
  for (std::size_t g = begin; g < end; ++g)
  {
    while (g >= meshes[mi].FirstTriangle + meshes[mi].triangles().size())
    {
      ++mi;
    }
    const PreparedMesh& m = meshes[mi];
    const Material& look = m.Source->Look;
    const PhongReflection& lighting = *m.Lighting;
    const std::array<int, 3>& t = m.triangles()[g - m.FirstTriangle];
    ++out.Stats.TrianglesIn;
    const Vec3& p0 = m.Position[static_cast<std::size_t>(t[0])];
    const Vec3& p1 = m.Position[static_cast<std::size_t>(t[1])];
    const Vec3& p2 = m.Position[static_cast<std::size_t>(t[2])];
    // Stage 2: backface culling.
    const bool back = BackfaceCuller::isBackFace(p0, p1, p2, eye);
    if (back && options.BackfaceCulling && (look.Opacity >= 1.0 || options.CullTranslucent))
    {
      ++out.Stats.Culled;
      continue;
    }
    const bool flip = back && options.TwoSidedLighting;
    // Stage 4a: trivial rejection by outcodes.
    std::uint8_t oc[3];
    for (int k = 0; k < 3; ++k)
    {
      oc[k] = PolygonClipper::outcode(m.Clip[static_cast<std::size_t>(t[k])]);
    }
    if (oc[0] & oc[1] & oc[2])
    {
      ++out.Stats.Rejected;
      continue;
    }
    // The same for the user's clipping planes: entirely outside one of them is rejected.
    bool userReject = false, userClip = false;
    for (const Vec4& q : m.UserPlanes)
    {
      int outside = 0;
      for (int k = 0; k < 3; ++k)
      {
        outside += PolygonClipper::distance(m.Clip[static_cast<std::size_t>(t[k])], q) < 0.0;
      }
      userReject = userReject || outside == 3;
      userClip = userClip || outside > 0;
    }
    if (userReject)
    {
      ++out.Stats.Rejected;
      continue;
    }
    const Vec3 faceNormal = unit(BackfaceCuller::polygonNormal(p0, p1, p2));
    ScreenPolygon sp;
    ClipVertex corners[3];
    Color3 mean{ 0, 0, 0 };
    for (int k = 0; k < 3; ++k)
    {
      const std::size_t i = static_cast<std::size_t>(t[k]);
      ClipVertex& v = corners[k];
      v.Clip = m.Clip[i];
      v.Position = m.Position[i];
      v.Normal = m.Normal.empty() ? faceNormal : m.Normal[i];
      v.Color = m.Color.empty() ? look.Color : m.Color[i];
      for (int c = 0; c < 3; ++c)
      {
        mean[c] += v.Color[c] / 3.0;
      }
      if (options.Shading == ShadingModel::Gouraud)
      {
        // Lighting at the corners (stage 7, Gouraud): precomputed for the front side.
        v.Color =
          (!flip && !m.Lit.empty())
            ? m.Lit[i]
            : clamp01(lighting.shade(v.Position, flip ? neg(v.Normal) : v.Normal, m.K, v.Color));
      }
    }
    PolygonRasterizer::Style& style = sp.Style;
    style.Shading = options.Shading;
    style.Lighting = &lighting;
    style.K = m.K;
    style.FlipNormals = flip;
    style.Opacity = look.Opacity;
    style.PerspectiveCorrect = options.PerspectiveCorrect;
    style.Id = static_cast<int>(g);
    if (options.Shading == ShadingModel::Flat)
    {
      // One colour per polygon: N_p (the culling normal) at the centroid, before clipping, so
      // that the pieces of a clipped polygon share it.
      const Vec3 c{
        (p0[0] + p1[0] + p2[0]) / 3, (p0[1] + p1[1] + p2[1]) / 3, (p0[2] + p1[2] + p2[2]) / 3
      };
      style.FlatColor = clamp01(lighting.shade(c, flip ? neg(faceNormal) : faceNormal, m.K, mean));
    }
    sp.SortDepth = (p0[2] + p1[2] + p2[2]) / 3.0;
    if (!(oc[0] | oc[1] | oc[2]) && !userClip)
    {
      appendPolygon(out, corners, 3, sp, camera);
    }
    else
    {
      clipped.assign(corners, corners + 3);
      // Stage 4b: Sutherland-Hodgman where the triangle crosses the boundary.
      if (oc[0] | oc[1] | oc[2])
      {
        ++out.Stats.Clipped;
        clipped = PolygonClipper::clip(clipped);
        if (clipped.empty())
        {
          continue;
        }
      }
      // Stage 4c: the user's planes, the same Sutherland-Hodgman pass in homogeneous space.
      if (userClip)
      {
        if (!(oc[0] | oc[1] | oc[2]))
        {
          ++out.Stats.Clipped;
        }
        for (const Vec4& q : m.UserPlanes)
        {
          clipped = PolygonClipper::clipAgainst(clipped, q);
          if (clipped.size() < 3)
          {
            break;
          }
        }
        if (clipped.size() < 3)
        {
          continue;
        }
      }
      appendPolygon(out, clipped.data(), clipped.size(), sp, camera);
    }
    ++out.Stats.Rasterized;
    (look.Opacity < 1.0 ? out.Translucent : out.Opaque).push_back(sp);
  }
}

void processLinesAndPoints(const PreparedMesh& m,
  const SeedTransform& projection,
  const Vec3& eye,
  const SoftwareCamera& camera,
  const SoftwareOptions& options,
  GeometryOutput& out)
{
  const Material& look = m.Source->Look;
  const PhongReflection& lighting = *m.Lighting;
  // Edges on a surface: pulled towards the eye along the projector (same pixels, nearer).
  const double pull = look.Style == Representation::SurfaceWithEdges ? options.EdgeDepthBias : 0.0;
  auto vertex = [&](int i)
  {
    const std::size_t k = static_cast<std::size_t>(i);
    ClipVertex v;
    v.Clip = m.Clip[k];
    v.Position = m.Position[k];
    if (pull != 0.0)
    {
      const Vec3& p = m.Position[k];
      const Vec3 q{ eye[0] + (1.0 - pull) * (p[0] - eye[0]),
        eye[1] + (1.0 - pull) * (p[1] - eye[1]),
        eye[2] + (1.0 - pull) * (p[2] - eye[2]) };
      v.Clip = projection.apply({ q[0], q[1], q[2], 1.0 });
    }
    const Color3 base = m.Color.empty() ? look.Color : m.Color[k];
    if (!m.LinesUseVertexColors)
    {
      v.Color = m.LineColor;
    }
    else if (!m.Normal.empty())
    {
      v.Color = clamp01(lighting.shade(v.Position, m.Normal[k], m.K, base));
    }
    else
    {
      v.Color = base;
    }
    return v;
  };
  if (!m.Topology)
  {
    return;
  }
  for (const auto& [ia, ib] : m.Topology->Lines)
  {
    ClipVertex a = vertex(ia), b = vertex(ib);
    if (!PolygonClipper::clipSegment(a, b) ||
        (!m.UserPlanes.empty() && !PolygonClipper::clipSegment(a, b, m.UserPlanes)))
    {
      continue;
    }
    ++out.Stats.Lines;
    out.Lines.push_back({ PerspectiveProjection::toWindow(a.Clip, camera.Width, camera.Height),
      PerspectiveProjection::toWindow(b.Clip, camera.Width, camera.Height),
      a.Color,
      b.Color });
  }
  for (int i : m.Topology->Points)
  {
    const ClipVertex v = vertex(i);
    if (PolygonClipper::outcode(v.Clip) != 0 ||
        std::any_of(m.UserPlanes.begin(),
          m.UserPlanes.end(),
          [&v](const Vec4& q) { return PolygonClipper::distance(v.Clip, q) < 0.0; }))
    {
      continue;
    }
    out.Points.push_back({ PerspectiveProjection::toWindow(v.Clip, camera.Width, camera.Height),
      v.Color,
      std::max(1, static_cast<int>(std::lround(look.PointSize))) });
  }
}

void add(SoftwareStatistics& a, const SoftwareStatistics& b)
{
  a.TrianglesIn += b.TrianglesIn;
  a.Culled += b.Culled;
  a.Rejected += b.Rejected;
  a.Clipped += b.Clipped;
  a.Rasterized += b.Rasterized;
  a.Lines += b.Lines;
  a.PixelsWritten += b.PixelsWritten;
}

/** Bounds of the meshes in world coordinates (xmin xmax ymin ymax zmin zmax). */
bool worldBounds(const std::vector<SoftwareMesh>& meshes, double out[6])
{
  bool any = false;
  out[0] = out[2] = out[4] = HUGE_VAL;
  out[1] = out[3] = out[5] = -HUGE_VAL;
  for (const SoftwareMesh& m : meshes)
  {
    if (!m.Surface || m.Surface->GetNumberOfPoints() == 0)
    {
      continue;
    }
    double b[6];
    m.Surface->GetBounds(b);
    for (int c = 0; c < 8; ++c)
    {
      const Vec3 p = m.World.applyPoint({ b[c & 1], b[2 + ((c >> 1) & 1)], b[4 + ((c >> 2) & 1)] });
      for (int k = 0; k < 3; ++k)
      {
        out[2 * k] = std::min(out[2 * k], p[static_cast<std::size_t>(k)]);
        out[2 * k + 1] = std::max(out[2 * k + 1], p[static_cast<std::size_t>(k)]);
      }
    }
    any = true;
  }
  return any;
}
} // namespace

SoftwareRenderer::SoftwareRenderer()
  : OwnCache(std::make_unique<GeometryCache>())
  , Cache(OwnCache.get())
  , Target(nullptr)
{
}

SoftwareRenderer::SoftwareRenderer(GeometryCache& cache, Reporter* reporter)
  : Cache(&cache)
  , Target(reporter)
{
}

SoftwareRenderer::~SoftwareRenderer() = default;

std::vector<SoftwareMesh> SoftwareRenderer::meshes(const Scene& scene,
  std::vector<std::string>* errors)
{
  std::vector<SoftwareMesh> out;
  const ShadingSettings shading = ShadingSettings::fromScene(scene);
  for (NodeId id : scene.depthFirst())
  {
    const Node& node = scene.at(id);
    if (node.Object.Type == ObjectSpec::Kind::None || !scene.visibleInWorld(id) ||
        node.Look.Opacity <= 0.0)
    {
      continue;
    }
    try
    {
      SoftwareMesh m;
      m.Surface = this->Cache->object(node.Object, scene, this->Target);
      m.World = scene.worldTransform(id);
      m.Look = node.Look;
      m.Name = node.Name;
      if (const ShadingSettings::Object* o = shading.object(node.Name))
      {
        m.Shading = o->Look;
      }
      m.ClipPlanes = shading.planesFor(node.Name);
      m.Highlight = shading.Highlight;
      if (m.Surface)
      {
        out.push_back(std::move(m));
      }
    }
    catch (const Error& e)
    {
      const std::string text = "'" + node.Name + "': " + e.what();
      if (this->Target)
      {
        this->Target->error(text);
      }
      if (errors)
      {
        errors->push_back(text);
      }
    }
  }
  return out;
}

SoftwareCamera SoftwareRenderer::camera(const CameraSpec& spec,
  const std::vector<SoftwareMesh>& meshes,
  int width,
  int height)
{
  // vtkRenderer::ResetCameraClippingRange: the bounds' depth range, widened by half its
  // length each way, near at least 1/1000 of far (VTK's tolerance for 24-bit depth).
  double nearZ = 0.01, farZ = 1000.0;
  double b[6];
  if (worldBounds(meshes, b))
  {
    const Transform view =
      PerspectiveProjection::lookAt(spec.Position, spec.FocalPoint, spec.ViewUp);
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (int c = 0; c < 8; ++c)
    {
      const Vec3 p = view.applyPoint({ b[c & 1], b[2 + ((c >> 1) & 1)], b[4 + ((c >> 2) & 1)] });
      lo = std::min(lo, -p[2]);
      hi = std::max(hi, -p[2]);
    }
    lo = std::max(lo, 0.0);
    lo = 0.99 * lo - (hi - lo) * 0.5;
    hi = 1.01 * hi + (hi - lo) * 0.5;
    if (lo >= hi)
    {
      lo = 0.01 * hi;
    }
    if (lo < 0.001 * hi)
    {
      lo = 0.001 * hi;
    }
    if (hi > 0)
    {
      nearZ = lo;
      farZ = hi;
    }
  }
  return SoftwareCamera::fromSpec(spec, width, height, nearZ, farZ);
}

SoftwareCamera SoftwareRenderer::camera(const Scene& scene, int width, int height)
{
  const std::vector<SoftwareMesh> list = this->meshes(scene);
  CameraSpec spec;
  if (scene.Camera)
  {
    spec = *scene.Camera;
  }
  else
  {
    // SceneRenderer's default: from +z, turned 30 degrees about up and raised 20 degrees,
    // at the distance where the bounding sphere fills the view angle.
    double b[6];
    Vec3 centre{ 0, 0, 0 };
    double radius = 0.5;
    if (worldBounds(list, b))
    {
      centre = { (b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2 };
      radius = 0.5 * std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
                               (b[5] - b[4]) * (b[5] - b[4]));
      radius = radius > 0 ? radius : 0.5;
    }
    const double az = 30.0 * M_PI / 180.0, el = 20.0 * M_PI / 180.0;
    const Vec3 dir{ std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az) };
    const double distance = radius / std::sin(spec.ViewAngle * M_PI / 360.0);
    spec.FocalPoint = centre;
    spec.Position = {
      centre[0] + distance * dir[0], centre[1] + distance * dir[1], centre[2] + distance * dir[2]
    };
    spec.ViewUp = { 0, 1, 0 };
  }
  SoftwareCamera c = camera(spec, list, width, height);
  c.Background = scene.Back.Bottom;
  if (scene.Back.Gradient)
  {
    c.BackgroundTop = scene.Back.Top;
  }
  return c;
}

SoftwareFrame SoftwareRenderer::render(const Scene& scene,
  const SoftwareCamera& camera,
  const SoftwareOptions& options)
{
  std::vector<std::string> errors;
  const std::vector<SoftwareMesh> list = this->meshes(scene, &errors);
  // The section's lights, as applySceneShading puts them into the OpenGL renderer (the
  // highlight term is per mesh already).
  SoftwareOptions withLights = options;
  if (options.SceneLights)
  {
    const ShadingSettings shading = ShadingSettings::fromScene(scene);
    if (!shading.Lights.empty())
    {
      withLights.Lights = shading.Lights;
    }
  }
  SoftwareFrame frame = render(list, camera, withLights);
  frame.Errors = std::move(errors);
  return frame;
}

SoftwareFrame SoftwareRenderer::render(const std::vector<SoftwareMesh>& meshes,
  const SoftwareCamera& camera,
  const SoftwareOptions& options)
{
  const Clock::time_point start = Clock::now();
  const double mainCpu0 = threadCpu();
  CpuLedger ledger;
  currentLedger() = &ledger;
  struct Detach
  {
    ~Detach() { currentLedger() = nullptr; }
  } detach;
  if (camera.Width < 1 || camera.Height < 1)
  {
    throw Error("software renderer", "the image needs a size of at least 1 x 1");
  }
  int threads =
    options.Threads > 0 ? options.Threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::clamp(threads, 1, camera.Height);

  const Vec3 eye = PerspectiveProjection::centreOfProjection(camera.Projection);
  // Both highlight terms; each mesh takes the one it asks for (else the options').
  const PhongReflection lightingRV(options.Lights,
    camera.View,
    options.AmbientLight,
    PhongReflection::Highlight::ReflectionVector,
    options.LocalViewer,
    eye);
  const PhongReflection lightingNH(options.Lights,
    camera.View,
    options.AmbientLight,
    PhongReflection::Highlight::HalfVector,
    options.LocalViewer,
    eye);
  const Transform worldToClip = camera.Projection * camera.View;
  std::size_t userPlanes = 0;
  for (const ClipPlane& p : options.ClipPlanes)
  {
    userPlanes += p.Enabled;
  }
  const SeedTransform view = SeedTransform::fromTransform(camera.View);
  const SeedTransform projection = SeedTransform::fromTransform(camera.Projection);

  // Stage 1a on this thread, per mesh: the clipping-plane limit, then the topology (the cell
  // traversal: triangles, edges, lines, points as flat arrays). It comes from
  // MeshTopologyCache while the surface's MTime is the one it was built at; the missing ones
  // are built on the threads, one surface per task (meshes may share a vtkPolyData: the
  // geometry cache hands the same surface to every node with the same source, and each
  // surface is built once).
  for (const SoftwareMesh& mesh : meshes)
  {
    std::size_t planes = userPlanes;
    for (const ClipPlane& p : mesh.ClipPlanes)
    {
      planes += p.Enabled;
    }
    if (planes > static_cast<std::size_t>(ShadingSettings::MaxClipPlanes))
    {
      throw Error("software renderer",
        "'" + mesh.Name + "' has " + std::to_string(planes) + " clipping planes; at most " +
          std::to_string(ShadingSettings::MaxClipPlanes) + " are supported");
    }
  }
  MeshTopologyCache& topologyCache = MeshTopologyCache::instance();
  std::vector<std::shared_ptr<const MeshTopology>> topology(meshes.size());
  auto sameTopology = [&](std::size_t a, std::size_t b) {
    return meshes[a].Surface == meshes[b].Surface && meshes[a].Look.Style == meshes[b].Look.Style;
  };
  std::vector<std::size_t> missing; // the first mesh of each surface still to traverse
  for (std::size_t i = 0; i < meshes.size(); ++i)
  {
    if (options.CacheTopology)
    {
      topology[i] = topologyCache.find(meshes[i].Surface, meshes[i].Look.Style, options.Lines);
    }
    if (!topology[i] &&
        std::none_of(
          missing.begin(), missing.end(), [&](std::size_t j) { return sameTopology(i, j); }))
    {
      missing.push_back(i);
    }
  }
  if (!missing.empty())
  {
    std::vector<std::shared_ptr<const MeshTopology>> built(missing.size());
    parallelParts(std::min(threads, static_cast<int>(missing.size())),
      missing.size(),
      [&](std::size_t b, std::size_t e, int)
      {
        for (std::size_t k = b; k < e; ++k)
        {
          const SoftwareMesh& mesh = meshes[missing[k]];
          built[k] = std::make_shared<const MeshTopology>(
            MeshTopology::build(mesh.Surface, mesh.Look.Style, options.Lines));
        }
      });
    for (std::size_t k = 0; k < missing.size(); ++k)
    {
      const std::size_t first = missing[k];
      if (options.CacheTopology)
      {
        topologyCache.insert(
          meshes[first].Surface, meshes[first].Look.Style, options.Lines, built[k]);
      }
      for (std::size_t i = first; i < meshes.size(); ++i)
      {
        if (!topology[i] && sameTopology(i, first))
        {
          topology[i] = built[k];
        }
      }
    }
  }
  // The rest of stage 1a: material, planes in clip space, matrices, per-vertex storage.
  WorkspaceLease lease;
  Workspace& space = *lease;
  std::vector<PreparedMesh>& prepared = space.Prepared;
  prepared.resize(meshes.size());
  std::size_t vertices = 0;
  for (std::size_t i = 0; i < meshes.size(); ++i)
  {
    const PhongReflection::Highlight h = meshes[i].Highlight.value_or(options.Highlight);
    setUp(prepared[i],
      meshes[i],
      view,
      h == PhongReflection::Highlight::HalfVector ? lightingNH : lightingRV,
      worldToClip,
      options,
      topology[i]);
    prepared[i].FirstVertex = vertices;
    vertices += prepared[i].VertexCount;
  }
  // Stage 1b: the vertices of all meshes as one sequence, cut into one contiguous part per
  // thread (a part may span several meshes or a piece of one).
  parallelParts(vertices >= 4096 ? threads : 1,
    vertices,
    [&](std::size_t b, std::size_t e, int)
    {
      for (PreparedMesh& m : prepared)
      {
        const std::size_t lo = std::max(b, m.FirstVertex);
        const std::size_t hi = std::min(e, m.FirstVertex + m.VertexCount);
        if (lo < hi)
        {
          vertexStage(m, projection, lo - m.FirstVertex, hi - m.FirstVertex);
        }
      }
    });
  std::size_t triangles = 0;
  for (PreparedMesh& m : prepared)
  {
    m.FirstTriangle = triangles;
    triangles += m.triangles().size();
  }

  // Stages 2-4 in chunks of ChunkTriangles triangles in scene order, taken by the threads as
  // they come free (a translucent mesh, never culled, costs more per triangle than a closed
  // one, so equal ranges per thread would not balance); each chunk keeps its own output, and
  // the chunks are drawn in order. Task 0 is the lines and points of all meshes.
  constexpr std::size_t ChunkTriangles = 1024;
  const std::size_t chunks = (triangles + ChunkTriangles - 1) / ChunkTriangles;
  std::vector<GeometryOutput>& parts = space.Parts;
  parts.resize(chunks);
  GeometryOutput& extras = space.Extras;
  extras.clear();
  for (GeometryOutput& part : parts)
  {
    part.clear();
  }
  std::atomic<std::size_t> nextTask{ 0 };
  parallelParts(std::min(threads, static_cast<int>(chunks) + 1),
    static_cast<std::size_t>(threads),
    [&](std::size_t, std::size_t, int)
    {
      for (std::size_t task = nextTask++; task <= chunks; task = nextTask++)
      {
        if (task == 0)
        {
          for (const PreparedMesh& m : prepared)
          {
            if (m.Source && !m.Position.empty())
            {
              processLinesAndPoints(m, projection, eye, camera, options, extras);
            }
          }
          continue;
        }
        GeometryOutput& part = parts[task - 1];
        const std::size_t b = (task - 1) * ChunkTriangles;
        processTriangles(
          prepared, b, std::min(b + ChunkTriangles, triangles), eye, camera, options, part);
        // Translucent polygons back to front (most negative view z first), ties in scene
        // order; the chunks are merged below.
        std::stable_sort(part.Translucent.begin(),
          part.Translucent.end(),
          [](const ScreenPolygon& x, const ScreenPolygon& y) { return x.SortDepth < y.SortDepth; });
      }
    });
  SoftwareStatistics geometryStats = extras.Stats;
  // The chunks' sorted translucent lists merged: an earlier chunk's polygon comes first among
  // equal depths, so this is a stable sort of all of them in scene order (chunk after chunk).
  struct PolygonRef
  {
    const GeometryOutput* Part;
    const ScreenPolygon* Polygon;
  };
  auto nearer = [](const PolygonRef& a, const PolygonRef& b)
  { return a.Polygon->SortDepth < b.Polygon->SortDepth; };
  std::vector<PolygonRef> translucent, merged, next;
  for (const GeometryOutput& part : parts)
  {
    add(geometryStats, part.Stats);
    next.clear();
    for (const ScreenPolygon& sp : part.Translucent)
    {
      next.push_back({ &part, &sp });
    }
    merged.clear();
    std::merge(translucent.begin(),
      translucent.end(),
      next.begin(),
      next.end(),
      std::back_inserter(merged),
      nearer);
    translucent.swap(merged);
  }
  const Clock::time_point geometryDone = Clock::now();

  // Stages 5-7 per thread on its bands of rows.
  if (!space.Target || space.Target->width() != camera.Width ||
      space.Target->height() != camera.Height ||
      space.Target->depth().bits() != options.DepthBits ||
      space.Target->keepsIds() != options.TriangleIds)
  {
    space.Target = std::make_unique<FrameBuffer>(
      camera.Width, camera.Height, options.DepthBits, options.TriangleIds, false);
  }
  FrameBuffer& target = *space.Target; // every pixel is cleared by its thread below
  SoftwareFrame frame;
  const vtkIdType pixelCount = static_cast<vtkIdType>(camera.Width) * camera.Height;
  if (space.Pixels && space.Pixels->GetReferenceCount() == 1 &&
      space.Pixels->GetNumberOfComponents() == 3 && space.Pixels->GetNumberOfTuples() == pixelCount)
  {
    // The last frame's pixels, released by their image: no fresh pages to fault in.
    frame.Image = vtkSmartPointer<vtkImageData>::New();
    frame.Image->SetDimensions(camera.Width, camera.Height, 1);
    space.Pixels->SetName("RGB");
    space.Pixels->Modified();
    frame.Image->GetPointData()->SetScalars(space.Pixels);
  }
  else
  {
    frame.Image = target.newImage();
    space.Pixels = vtkUnsignedCharArray::SafeDownCast(frame.Image->GetPointData()->GetScalars());
  }
  unsigned char* rgb = space.Pixels->GetPointer(0);
  const Color3 bottom = camera.Background;
  const Color3 top = camera.BackgroundTop.value_or(camera.Background);
  std::vector<std::size_t> written(static_cast<std::size_t>(threads), 0);
  if (threads > 1 && options.BandRows > 0 && options.BinnedBands)
  {
    // Binned: every polygon is listed in the bands its rows touch, then the threads take the
    // bands one at a time as they come free and clear, draw and convert each band while its
    // rows (BandRows x width x 16 bytes) are in their cache. The lists are built in parallel,
    // segment s of the scene order by thread s, and a band's lists are drawn segment after
    // segment, so every pixel sees the polygons in scene order, as on the serial path.
    const int bandRows = options.BandRows;
    const int bands = (camera.Height + bandRows - 1) / bandRows;
    const std::size_t segments = static_cast<std::size_t>(threads);
    const std::size_t nb = static_cast<std::size_t>(bands);
    std::vector<std::vector<PolygonRef>> opaqueBins(segments * nb), translucentBins(segments * nb);
    parallelParts(threads,
      segments,
      [&](std::size_t, std::size_t, int p)
      {
        const std::size_t s = static_cast<std::size_t>(p);
        auto bin = [&](std::vector<std::vector<PolygonRef>>& bins, const PolygonRef& r)
        {
          const int first = std::max(r.Polygon->FirstRow, 0);
          const int last = std::min(r.Polygon->LastRow, camera.Height - 1);
          for (int b = first / bandRows; first <= last && b <= last / bandRows; ++b)
          {
            bins[s * nb + static_cast<std::size_t>(b)].push_back(r);
          }
        };
        for (std::size_t i = parts.size() * s / segments; i < parts.size() * (s + 1) / segments;
             ++i)
        {
          for (const ScreenPolygon& sp : parts[i].Opaque)
          {
            bin(opaqueBins, { &parts[i], &sp });
          }
        }
        for (std::size_t i = translucent.size() * s / segments;
             i < translucent.size() * (s + 1) / segments;
             ++i)
        {
          bin(translucentBins, translucent[i]);
        }
      });
    std::atomic<int> nextBand{ 0 };
    parallelParts(threads,
      segments,
      [&](std::size_t, std::size_t, int p)
      {
        PolygonRasterizer::Rows rows;
        rows.BandRows = bandRows;
        rows.Height = camera.Height;
        PolygonRasterizer raster(target, rows);
        std::size_t count = 0;
        auto draw = [&](const PolygonRef& r)
        {
          count += raster.drawPolygon(r.Part->Vertices.data() + r.Polygon->First,
            r.Part->Window.data() + r.Polygon->First,
            r.Polygon->Count,
            r.Polygon->Style);
        };
        for (int band = nextBand++; band < bands; band = nextBand++)
        {
          rows.Band = band;
          raster.setRows(rows);
          const int y0 = rows.begin(), y1 = rows.end();
          target.clearRows(bottom, top, y0, y1);
          for (std::size_t s = 0; s < segments; ++s)
          {
            for (const PolygonRef& r : opaqueBins[s * nb + static_cast<std::size_t>(band)])
            {
              draw(r);
            }
          }
          for (const ScreenLine& l : extras.Lines)
          {
            count += raster.drawLine(l.A, l.B, l.ColorA, l.ColorB, 0.0);
          }
          for (const ScreenPoint& pt : extras.Points)
          {
            count += raster.drawPoint(pt.P, pt.Color, pt.Size, 0.0);
          }
          for (std::size_t s = 0; s < segments; ++s)
          {
            for (const PolygonRef& r : translucentBins[s * nb + static_cast<std::size_t>(band)])
            {
              draw(r);
            }
          }
          target.writeRows(rgb, y0, y1);
        }
        written[static_cast<std::size_t>(p)] = count;
      });
  }
  else
  {
    parallelParts(threads,
      static_cast<std::size_t>(threads),
      [&](std::size_t, std::size_t, int p)
      {
        PolygonRasterizer::Rows rows;
        rows.Parts = threads;
        rows.Index = p;
        rows.BandRows = options.BandRows;
        rows.Height = camera.Height;
        target.clearRows(bottom, top, [&rows](int y) { return rows.owns(y); });
        PolygonRasterizer raster(target, rows);
        std::size_t count = 0;
        auto draw = [&](const GeometryOutput& part, const ScreenPolygon& sp)
        {
          if (rows.ownsAny(sp.FirstRow, sp.LastRow))
          {
            count += raster.drawPolygon(
              part.Vertices.data() + sp.First, part.Window.data() + sp.First, sp.Count, sp.Style);
          }
        };
        for (const GeometryOutput& part : parts)
        {
          for (const ScreenPolygon& sp : part.Opaque)
          {
            draw(part, sp);
          }
        }
        for (const ScreenLine& l : extras.Lines)
        {
          count += raster.drawLine(l.A, l.B, l.ColorA, l.ColorB, 0.0);
        }
        for (const ScreenPoint& pt : extras.Points)
        {
          count += raster.drawPoint(pt.P, pt.Color, pt.Size, 0.0);
        }
        for (const PolygonRef& r : translucent)
        {
          draw(*r.Part, *r.Polygon);
        }
        target.writeRows(rgb, [&rows](int y) { return rows.owns(y); });
        written[static_cast<std::size_t>(p)] = count;
      });
  }
  const Clock::time_point rasterDone = Clock::now();

  if (options.TriangleIds)
  {
    frame.TriangleIds = target.ids();
  }
  for (const PreparedMesh& m : prepared)
  {
    frame.MeshFirstTriangle.push_back(m.FirstTriangle);
  }
  frame.Stats = geometryStats;
  for (std::size_t c : written)
  {
    frame.Stats.PixelsWritten += c;
  }
  frame.Stats.Threads = threads;
  frame.Stats.GeometrySeconds = seconds(start, geometryDone);
  frame.Stats.RasterSeconds = seconds(geometryDone, rasterDone);
  frame.Stats.TotalSeconds = seconds(start, Clock::now());
  // Main thread alone (its serial work plus its parts) and the other threads' parts.
  const double mainCpu = threadCpu() - mainCpu0;
  frame.Stats.CpuSeconds = mainCpu + (ledger.Sum - ledger.OnMain);
  frame.Stats.CriticalCpuSeconds = (mainCpu - ledger.OnMain) + ledger.Longest;
  return frame;
}
} // namespace parallax
