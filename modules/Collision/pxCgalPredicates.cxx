// SPDX-License-Identifier: GPL-3.0-or-later
// The one CGAL translation unit of Parallax::Collision (CGAL 5.5, Epick: exact predicates).
#include "pxCgalPredicates.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/intersections.h>

#include <algorithm>

namespace parallax
{
namespace cgal
{
namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Segment = Kernel::Segment_3;
using Triangle = Kernel::Triangle_3;
using Mesh = CGAL::Surface_mesh<Point>;

Point point(const double* p)
{
  return Point(p[0], p[1], p[2]);
}

/** A triangle, or the segment or point it degenerates to (exactly). */
struct Simplex
{
  int Dimension = 2; // 2 triangle, 1 segment, 0 point
  Point P[3];

  Simplex(const double* a, const double* b, const double* c)
  {
    this->P[0] = point(a);
    this->P[1] = point(b);
    this->P[2] = point(c);
    if (!CGAL::collinear(this->P[0], this->P[1], this->P[2]))
    {
      return;
    }
    // Collinear corners: lexicographic order is an order along the line, so the segment
    // between the lexicographic extremes covers all three (exact comparisons).
    const Point lo = std::min({ this->P[0], this->P[1], this->P[2] });
    const Point hi = std::max({ this->P[0], this->P[1], this->P[2] });
    this->P[0] = lo;
    this->P[1] = hi;
    this->Dimension = lo == hi ? 0 : 1;
  }
};

bool intersect(const Simplex& a, const Simplex& b)
{
  if (a.Dimension < b.Dimension)
  {
    return intersect(b, a);
  }
  if (a.Dimension == 2)
  {
    const Triangle ta(a.P[0], a.P[1], a.P[2]);
    if (b.Dimension == 2)
    {
      return CGAL::do_intersect(ta, Triangle(b.P[0], b.P[1], b.P[2]));
    }
    if (b.Dimension == 1)
    {
      return CGAL::do_intersect(ta, Segment(b.P[0], b.P[1]));
    }
    return ta.has_on(b.P[0]);
  }
  if (a.Dimension == 1)
  {
    const Segment sa(a.P[0], a.P[1]);
    if (b.Dimension == 1)
    {
      return CGAL::do_intersect(sa, Segment(b.P[0], b.P[1]));
    }
    return sa.has_on(b.P[0]);
  }
  return a.P[0] == b.P[0];
}
} // namespace

bool collinear(const double* p, const double* q, const double* r)
{
  return CGAL::collinear(point(p), point(q), point(r));
}

bool trianglesIntersect(const double* a0,
  const double* a1,
  const double* a2,
  const double* b0,
  const double* b1,
  const double* b2)
{
  return intersect(Simplex(a0, a1, a2), Simplex(b0, b1, b2));
}

void triangleContact(const double* a0,
  const double* a1,
  const double* a2,
  const double* b0,
  const double* b1,
  const double* b2,
  std::vector<std::array<double, 6>>& segments)
{
  const Triangle ta(point(a0), point(a1), point(a2));
  const Triangle tb(point(b0), point(b1), point(b2));
  if (ta.is_degenerate() || tb.is_degenerate())
  {
    return;
  }
  const auto result = CGAL::intersection(ta, tb);
  if (!result)
  {
    return;
  }
  auto add = [&segments](const Point& p, const Point& q)
  {
    segments.push_back({ CGAL::to_double(p.x()),
      CGAL::to_double(p.y()),
      CGAL::to_double(p.z()),
      CGAL::to_double(q.x()),
      CGAL::to_double(q.y()),
      CGAL::to_double(q.z()) });
  };
  if (const Point* p = boost::get<Point>(&*result))
  {
    add(*p, *p);
  }
  else if (const Segment* s = boost::get<Segment>(&*result))
  {
    add(s->source(), s->target());
  }
  else if (const Triangle* t = boost::get<Triangle>(&*result))
  {
    add(t->vertex(0), t->vertex(1));
    add(t->vertex(1), t->vertex(2));
    add(t->vertex(2), t->vertex(0));
  }
  else if (const auto* polygon = boost::get<std::vector<Point>>(&*result))
  {
    for (std::size_t i = 0; i < polygon->size(); ++i)
    {
      add((*polygon)[i], (*polygon)[(i + 1) % polygon->size()]);
    }
  }
}

bool sweptTriangleIntersects(const double* a0,
  const double* a1,
  const double* a2,
  const double* d,
  const double* b0,
  const double* b1,
  const double* b2)
{
  const double* a[3] = { a0, a1, a2 };
  double e[3][3];
  for (int i = 0; i < 3; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      e[i][k] = a[i][k] + d[k];
    }
  }
  const Simplex b(b0, b1, b2);
  // The boundary of the prism conv(A, A + d): both caps and the three swept edges.
  if (intersect(Simplex(a0, a1, a2), b) || intersect(Simplex(e[0], e[1], e[2]), b))
  {
    return true;
  }
  for (int i = 0; i < 3; ++i)
  {
    const int j = (i + 1) % 3;
    if (intersect(Simplex(a[i], a[j], e[j]), b) || intersect(Simplex(a[i], e[j], e[i]), b))
    {
      return true;
    }
  }
  // B does not meet the boundary: it meets the prism only if it lies inside, i.e. b0 = x + s d
  // with x in A, i.e. the segment [b0 - d, b0] meets A.
  const double back[3] = { b0[0] - d[0], b0[1] - d[1], b0[2] - d[2] };
  return intersect(Simplex(a0, a1, a2), Simplex(back, b0, b0));
}

bool isClosedMesh(const std::vector<std::array<double, 3>>& points,
  const std::vector<std::array<int, 3>>& tris)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  std::vector<Point> pts;
  pts.reserve(points.size());
  for (const auto& p : points)
  {
    pts.push_back(point(p.data()));
  }
  std::vector<std::vector<std::size_t>> polygons;
  polygons.reserve(tris.size());
  for (const auto& t : tris)
  {
    polygons.push_back({ static_cast<std::size_t>(t[0]),
      static_cast<std::size_t>(t[1]),
      static_cast<std::size_t>(t[2]) });
  }
  PMP::merge_duplicate_points_in_polygon_soup(pts, polygons);
  if (!PMP::orient_polygon_soup(pts, polygons))
  {
    return false;
  }
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons))
  {
    return false;
  }
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(pts, polygons, mesh);
  return !mesh.is_empty() && CGAL::is_closed(mesh) && CGAL::is_triangle_mesh(mesh);
}

struct InsideOracle::Internal
{
  Mesh Surface;
  std::unique_ptr<CGAL::Side_of_triangle_mesh<Mesh, Kernel>> Side;
};

InsideOracle::InsideOracle(const std::vector<std::array<double, 3>>& points,
  const std::vector<std::array<int, 3>>& tris)
  : Impl(new Internal)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  std::vector<Point> pts;
  for (const auto& p : points)
  {
    pts.push_back(point(p.data()));
  }
  std::vector<std::vector<std::size_t>> polygons;
  for (const auto& t : tris)
  {
    polygons.push_back({ static_cast<std::size_t>(t[0]),
      static_cast<std::size_t>(t[1]),
      static_cast<std::size_t>(t[2]) });
  }
  PMP::merge_duplicate_points_in_polygon_soup(pts, polygons);
  PMP::orient_polygon_soup(pts, polygons);
  PMP::polygon_soup_to_polygon_mesh(pts, polygons, this->Impl->Surface);
  this->Impl->Side.reset(new CGAL::Side_of_triangle_mesh<Mesh, Kernel>(this->Impl->Surface));
}

InsideOracle::~InsideOracle() = default;

bool InsideOracle::contains(const double* p) const
{
  return (*this->Impl->Side)(point(p)) != CGAL::ON_UNBOUNDED_SIDE;
}
} // namespace cgal
} // namespace parallax
