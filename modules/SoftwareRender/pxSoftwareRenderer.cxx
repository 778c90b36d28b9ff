// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxSoftwareRenderer.h"

#include "pxBackfaceCuller.h"
#include "pxError.h"
#include "pxFrameBuffer.h"
#include "pxPerspectiveProjection.h"
#include "pxPolygonClipper.h"
#include "pxPolygonRasterizer.h"
#include "pxReporter.h"
#include "pxScene.h"
#include "pxSeedTransform.h"
#include "pxShadingSettings.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolygon.h>
#include <vtkTriangleStrip.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <exception>
#include <iterator>
#include <mutex>
#include <set>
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

/** Triangles of a polygon cell: a fan when convex, VTK's ear cutting otherwise. */
void triangulate(vtkPoints* points,
  vtkIdType n,
  const vtkIdType* ids,
  std::vector<std::array<int, 3>>& out)
{
  if (n < 3)
  {
    return;
  }
  if (n == 3)
  {
    out.push_back({ static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2]) });
    return;
  }
  std::vector<Vec3> p(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->GetPoint(ids[i], p[static_cast<std::size_t>(i)].data());
  }
  // Newell normal, then convexity: every corner turns the same way.
  Vec3 nn{ 0, 0, 0 };
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    const Vec3& a = p[i];
    const Vec3& b = p[(i + 1) % p.size()];
    nn[0] += (a[1] - b[1]) * (a[2] + b[2]);
    nn[1] += (a[2] - b[2]) * (a[0] + b[0]);
    nn[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  bool convex = true;
  for (std::size_t i = 0; i < p.size() && convex; ++i)
  {
    const Vec3& a = p[i];
    const Vec3& b = p[(i + 1) % p.size()];
    const Vec3& c = p[(i + 2) % p.size()];
    const Vec3 turn = BackfaceCuller::polygonNormal(a, b, c);
    convex = dot(turn, nn) >= 0.0;
  }
  if (!convex)
  {
    vtkNew<vtkPolygon> polygon;
    polygon->GetPointIds()->SetNumberOfIds(n);
    polygon->GetPoints()->SetNumberOfPoints(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      polygon->GetPointIds()->SetId(i, ids[i]);
      polygon->GetPoints()->SetPoint(i, p[static_cast<std::size_t>(i)].data());
    }
    vtkNew<vtkIdList> tris;
    if (polygon->Triangulate(tris) && tris->GetNumberOfIds() % 3 == 0 && tris->GetNumberOfIds() > 0)
    {
      for (vtkIdType t = 0; t < tris->GetNumberOfIds(); t += 3)
      {
        std::array<int, 3> tri;
        for (int k = 0; k < 3; ++k)
        {
          const vtkIdType local = tris->GetId(t + k);
          tri[k] = static_cast<int>(local >= 0 && local < n ? ids[local] : local);
        }
        out.push_back(tri);
      }
      return;
    }
  }
  for (vtkIdType i = 1; i + 1 < n; ++i)
  {
    out.push_back(
      { static_cast<int>(ids[0]), static_cast<int>(ids[i]), static_cast<int>(ids[i + 1]) });
  }
}

/** A mesh after stage 1: everything per vertex, in view and clip coordinates. */
struct PreparedMesh
{
  const SoftwareMesh* Source = nullptr;
  std::vector<Vec3> Position; // view coordinates
  std::vector<Vec4> Clip;
  std::vector<Vec3> Normal;  // view coordinates, unit; empty: use face normals
  std::vector<Color3> Color; // base colour per vertex; empty: the material colour
  std::vector<Color3> Lit;   // Gouraud: lit colour per vertex (front side)
  std::vector<std::array<int, 3>> Triangles;
  std::vector<std::pair<int, int>> Lines;
  std::vector<int> Points;
  Color3 LineColor{ 0, 0, 0 };
  bool LinesUseVertexColors = false;
  PhongReflection::Coefficients K;
  const PhongReflection* Lighting = nullptr; // R.V or N.H, as the mesh asks
  std::vector<Vec4> UserPlanes;              // clipping planes in clip coordinates
  std::size_t FirstTriangle = 0;             // global index of its first triangle
};

/** A polygon after stages 2-4, ready for scan conversion. */
struct ScreenPolygon
{
  std::vector<ClipVertex> Vertices;
  std::vector<WindowPoint> Window;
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

struct GeometryOutput
{
  std::vector<ScreenPolygon> Opaque;
  std::vector<ScreenPolygon> Translucent;
  std::vector<ScreenLine> Lines;
  std::vector<ScreenPoint> Points;
  SoftwareStatistics Stats;
};

void rowRange(ScreenPolygon& p)
{
  double lo = p.Window[0].Y, hi = p.Window[0].Y;
  for (const WindowPoint& w : p.Window)
  {
    lo = std::min(lo, w.Y);
    hi = std::max(hi, w.Y);
  }
  p.FirstRow = static_cast<int>(std::ceil(lo - 0.5));
  p.LastRow = static_cast<int>(std::ceil(hi - 0.5)) - 1;
}

/** Stage 1 for one mesh: vertices to view and clip space (row vectors), normals, colours. */
PreparedMesh prepare(const SoftwareMesh& mesh,
  const SeedTransform& view,
  const SeedTransform& projection,
  const PhongReflection& lighting,
  const Transform& worldToClip,
  const SoftwareOptions& options,
  int threads)
{
  PreparedMesh m;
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
  vtkPoints* points = poly ? poly->GetPoints() : nullptr;
  if (!points || points->GetNumberOfPoints() == 0)
  {
    return m;
  }
  const vtkIdType np = points->GetNumberOfPoints();
  // P . M_world . M_view: the seed's chain, applied to row vectors.
  const SeedTransform modelView = SeedTransform::fromTransform(mesh.World).then(view);
  const SeedTransform normalMatrix = modelView.normalMatrix();
  m.Position.resize(static_cast<std::size_t>(np));
  m.Clip.resize(static_cast<std::size_t>(np));
  vtkDataArray* normals = poly->GetPointData()->GetNormals();
  if (normals)
  {
    m.Normal.resize(static_cast<std::size_t>(np));
  }
  // Per vertex, in parallel over ranges of vertices for large meshes (only reads of the VTK
  // arrays, GetPoint/GetTuple into caller storage, which are thread-safe; each range writes its
  // own elements).
  const int vertexParts = np >= 4096 ? threads : 1;
  parallelParts(vertexParts,
    static_cast<std::size_t>(np),
    [&](std::size_t b, std::size_t e, int)
    {
      for (std::size_t k = b; k < e; ++k)
      {
        const vtkIdType i = static_cast<vtkIdType>(k);
        double p[3];
        points->GetPoint(i, p);
        const Vec4 v = modelView.apply({ p[0], p[1], p[2], 1.0 });
        m.Position[k] = { v[0] / v[3], v[1] / v[3], v[2] / v[3] };
        m.Clip[k] = projection.apply({ m.Position[k][0], m.Position[k][1], m.Position[k][2], 1.0 });
        if (normals)
        {
          double n[3];
          normals->GetTuple(i, n);
          m.Normal[k] = unit(normalMatrix.applyDirection({ n[0], n[1], n[2] }));
        }
      }
    });
  vtkDataArray* scalars = poly->GetPointData()->GetScalars();
  if (look.ScalarColoring && scalars && scalars->GetNumberOfTuples() == np)
  {
    m.Color.resize(static_cast<std::size_t>(np));
    const int nc = scalars->GetNumberOfComponents();
    if (scalars->GetDataType() == VTK_UNSIGNED_CHAR && nc >= 3)
    {
      for (vtkIdType i = 0; i < np; ++i)
      {
        m.Color[static_cast<std::size_t>(i)] = { scalars->GetComponent(i, 0) / 255.0,
          scalars->GetComponent(i, 1) / 255.0,
          scalars->GetComponent(i, 2) / 255.0 };
      }
    }
    else
    {
      // The first component, or the magnitude of several, over its range (as SceneRenderer
      // sets the mapper's scalar range).
      std::vector<double> value(static_cast<std::size_t>(np));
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
      for (vtkIdType i = 0; i < np; ++i)
      {
        m.Color[static_cast<std::size_t>(i)] =
          hueRamp((value[static_cast<std::size_t>(i)] - lo) / span);
      }
    }
  }
  auto baseColor = [&](int i) -> Color3
  { return m.Color.empty() ? look.Color : m.Color[static_cast<std::size_t>(i)]; };
  if (options.Shading == ShadingModel::Gouraud && !m.Normal.empty())
  {
    m.Lit.resize(static_cast<std::size_t>(np));
    parallelParts(vertexParts,
      static_cast<std::size_t>(np),
      [&](std::size_t b, std::size_t e, int)
      {
        for (std::size_t k = b; k < e; ++k)
        {
          m.Lit[k] = clamp01(
            lighting.shade(m.Position[k], m.Normal[k], m.K, baseColor(static_cast<int>(k))));
        }
      });
  }

  // Cells: polygons (triangulated) and strips become triangles; lines and vertices stay.
  const vtkIdType* ids = nullptr;
  vtkIdType n = 0;
  vtkCellArray* polys = poly->GetPolys();
  std::set<std::pair<int, int>> edges;
  const bool wantEdges = options.Lines && (look.Style == Representation::SurfaceWithEdges ||
                                            look.Style == Representation::Wireframe);
  // A polygon's triangles (unless only its edges or points are drawn) and its edges.
  auto addCell = [&](vtkIdType count, const vtkIdType* cellIds)
  {
    if (look.Style != Representation::Wireframe && look.Style != Representation::Points)
    {
      triangulate(points, count, cellIds, m.Triangles);
    }
    if (wantEdges)
    {
      for (vtkIdType i = 0; i < count; ++i)
      {
        const int a = static_cast<int>(cellIds[i]), b = static_cast<int>(cellIds[(i + 1) % count]);
        edges.insert({ std::min(a, b), std::max(a, b) });
      }
    }
  };
  auto cells = vtk::TakeSmartPointer(polys->NewIterator());
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell())
  {
    cells->GetCurrentCell(n, ids);
    addCell(n, ids);
  }
  vtkCellArray* strips = poly->GetStrips();
  if (strips->GetNumberOfCells() > 0)
  {
    vtkNew<vtkCellArray> tris;
    auto stripCells = vtk::TakeSmartPointer(strips->NewIterator());
    for (stripCells->GoToFirstCell(); !stripCells->IsDoneWithTraversal();
         stripCells->GoToNextCell())
    {
      stripCells->GetCurrentCell(n, ids);
      vtkTriangleStrip::DecomposeStrip(static_cast<int>(n), ids, tris);
    }
    auto triCells = vtk::TakeSmartPointer(tris->NewIterator());
    for (triCells->GoToFirstCell(); !triCells->IsDoneWithTraversal(); triCells->GoToNextCell())
    {
      triCells->GetCurrentCell(n, ids);
      addCell(n, ids);
    }
  }
  m.Lines.assign(edges.begin(), edges.end());
  if (options.Lines)
  {
    auto lineCells = vtk::TakeSmartPointer(poly->GetLines()->NewIterator());
    for (lineCells->GoToFirstCell(); !lineCells->IsDoneWithTraversal(); lineCells->GoToNextCell())
    {
      lineCells->GetCurrentCell(n, ids);
      for (vtkIdType i = 0; i + 1 < n; ++i)
      {
        m.Lines.emplace_back(static_cast<int>(ids[i]), static_cast<int>(ids[i + 1]));
      }
    }
    auto vertCells = vtk::TakeSmartPointer(poly->GetVerts()->NewIterator());
    for (vertCells->GoToFirstCell(); !vertCells->IsDoneWithTraversal(); vertCells->GoToNextCell())
    {
      vertCells->GetCurrentCell(n, ids);
      for (vtkIdType i = 0; i < n; ++i)
      {
        m.Points.push_back(static_cast<int>(ids[i]));
      }
    }
    if (look.Style == Representation::Points)
    {
      m.Points.clear();
      for (vtkIdType i = 0; i < np; ++i)
      {
        m.Points.push_back(static_cast<int>(i));
      }
    }
  }
  // Edges of surface_with_edges are dark (SceneRenderer's edge colour); wireframe lines and
  // lines cells take the surface's colours, lit at the vertices when there are normals.
  m.LinesUseVertexColors = look.Style != Representation::SurfaceWithEdges;
  m.LineColor = { 0.1, 0.1, 0.1 };
  return m;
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
  for (std::size_t g = begin; g < end; ++g)
  {
    while (g >= meshes[mi].FirstTriangle + meshes[mi].Triangles.size())
    {
      ++mi;
    }
    const PreparedMesh& m = meshes[mi];
    const Material& look = m.Source->Look;
    const PhongReflection& lighting = *m.Lighting;
    const std::array<int, 3>& t = m.Triangles[g - m.FirstTriangle];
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
    sp.Vertices.resize(3);
    Color3 mean{ 0, 0, 0 };
    for (int k = 0; k < 3; ++k)
    {
      const std::size_t i = static_cast<std::size_t>(t[k]);
      ClipVertex& v = sp.Vertices[static_cast<std::size_t>(k)];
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
    // Stage 4b: Sutherland-Hodgman where the triangle crosses the boundary.
    if (oc[0] | oc[1] | oc[2])
    {
      ++out.Stats.Clipped;
      sp.Vertices = PolygonClipper::clip(sp.Vertices);
      if (sp.Vertices.empty())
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
        sp.Vertices = PolygonClipper::clipAgainst(sp.Vertices, q);
        if (sp.Vertices.size() < 3)
        {
          break;
        }
      }
      if (sp.Vertices.size() < 3)
      {
        continue;
      }
    }
    // Stage 3: division by w and the viewport.
    sp.Window.resize(sp.Vertices.size());
    for (std::size_t k = 0; k < sp.Vertices.size(); ++k)
    {
      sp.Window[k] =
        PerspectiveProjection::toWindow(sp.Vertices[k].Clip, camera.Width, camera.Height);
    }
    rowRange(sp);
    ++out.Stats.Rasterized;
    (look.Opacity < 1.0 ? out.Translucent : out.Opaque).push_back(std::move(sp));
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
  for (const auto& [ia, ib] : m.Lines)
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
  for (int i : m.Points)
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

  // Stage 1, mesh after mesh (meshes may share one vtkPolyData: the cache hands the same
  // surface to every node with the same source); within a large mesh the per-vertex work runs
  // on the threads, the cell traversal serially.
  std::vector<PreparedMesh> prepared(meshes.size());
  for (std::size_t i = 0; i < meshes.size(); ++i)
  {
    const PhongReflection::Highlight h = meshes[i].Highlight.value_or(options.Highlight);
    std::size_t planes = userPlanes;
    for (const ClipPlane& p : meshes[i].ClipPlanes)
    {
      planes += p.Enabled;
    }
    if (planes > static_cast<std::size_t>(ShadingSettings::MaxClipPlanes))
    {
      throw Error("software renderer",
        "'" + meshes[i].Name + "' has " + std::to_string(planes) + " clipping planes; at most " +
          std::to_string(ShadingSettings::MaxClipPlanes) + " are supported");
    }
    prepared[i] = prepare(meshes[i],
      view,
      projection,
      h == PhongReflection::Highlight::HalfVector ? lightingNH : lightingRV,
      worldToClip,
      options,
      threads);
  }
  std::size_t triangles = 0;
  for (PreparedMesh& m : prepared)
  {
    m.FirstTriangle = triangles;
    triangles += m.Triangles.size();
  }

  // Stages 2-4 over ranges of triangles; the parts are concatenated in order.
  std::vector<GeometryOutput> parts(static_cast<std::size_t>(threads));
  parallelParts(threads,
    triangles,
    [&](std::size_t b, std::size_t e, int p)
    {
      if (b < e)
      {
        processTriangles(prepared, b, e, eye, camera, options, parts[static_cast<std::size_t>(p)]);
      }
    });
  GeometryOutput geometry = std::move(parts[0]);
  for (std::size_t p = 1; p < parts.size(); ++p)
  {
    add(geometry.Stats, parts[p].Stats);
    geometry.Opaque.insert(geometry.Opaque.end(),
      std::make_move_iterator(parts[p].Opaque.begin()),
      std::make_move_iterator(parts[p].Opaque.end()));
    geometry.Translucent.insert(geometry.Translucent.end(),
      std::make_move_iterator(parts[p].Translucent.begin()),
      std::make_move_iterator(parts[p].Translucent.end()));
  }
  for (const PreparedMesh& m : prepared)
  {
    if (m.Source && !m.Position.empty())
    {
      processLinesAndPoints(m, projection, eye, camera, options, geometry);
    }
  }
  // Translucent polygons back to front (most negative view z first), ties in scene order.
  std::stable_sort(geometry.Translucent.begin(),
    geometry.Translucent.end(),
    [](const ScreenPolygon& a, const ScreenPolygon& b) { return a.SortDepth < b.SortDepth; });
  const Clock::time_point geometryDone = Clock::now();

  // Stages 5-7 per thread on its bands of rows.
  FrameBuffer target(camera.Width, camera.Height, options.DepthBits, options.TriangleIds, false);
  SoftwareFrame frame;
  frame.Image = target.newImage();
  unsigned char* rgb =
    vtkUnsignedCharArray::SafeDownCast(frame.Image->GetPointData()->GetScalars())->GetPointer(0);
  const Color3 bottom = camera.Background;
  const Color3 top = camera.BackgroundTop.value_or(camera.Background);
  std::vector<std::size_t> written(static_cast<std::size_t>(threads), 0);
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
      for (const ScreenPolygon& sp : geometry.Opaque)
      {
        if (rows.ownsAny(sp.FirstRow, sp.LastRow))
        {
          count += raster.drawPolygon(sp.Vertices, sp.Window, sp.Style);
        }
      }
      for (const ScreenLine& l : geometry.Lines)
      {
        count += raster.drawLine(l.A, l.B, l.ColorA, l.ColorB, 0.0);
      }
      for (const ScreenPoint& pt : geometry.Points)
      {
        count += raster.drawPoint(pt.P, pt.Color, pt.Size, 0.0);
      }
      for (const ScreenPolygon& sp : geometry.Translucent)
      {
        if (rows.ownsAny(sp.FirstRow, sp.LastRow))
        {
          count += raster.drawPolygon(sp.Vertices, sp.Window, sp.Style);
        }
      }
      target.writeRows(rgb, [&rows](int y) { return rows.owns(y); });
      written[static_cast<std::size_t>(p)] = count;
    });
  const Clock::time_point rasterDone = Clock::now();

  if (options.TriangleIds)
  {
    frame.TriangleIds = target.ids();
  }
  for (const PreparedMesh& m : prepared)
  {
    frame.MeshFirstTriangle.push_back(m.FirstTriangle);
  }
  frame.Stats = geometry.Stats;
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
