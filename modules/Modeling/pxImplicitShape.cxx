// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxImplicitShape.h"

#include "pxError.h"
#include "pxMeshMeasures.h"
#include "pxVectorMath.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkFloatArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace parallax
{
struct ImplicitShape::Node
{
  Kind Type = Kind::Sphere;
  Vec3 Center{ 0.0, 0.0, 0.0 };
  Vec3 Size{ 1.0, 1.0, 1.0 }; // half sizes (box), normal (half-space)
  double A = 1.0;             // radius, major radius, rounding, offset, blend
  double B = 0.0;             // minor radius, height
  std::shared_ptr<const Node> Left, Right;
};

namespace
{
constexpr double Inf = std::numeric_limits<double>::infinity();

double smoothMin(double a, double b, double k)
{
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}

void requirePositive(double value, const std::string& where, const char* what)
{
  if (!(value > 0.0) || !std::isfinite(value))
  {
    throw Error(where, std::string(what) + " must be a positive number");
  }
}
} // namespace

ImplicitShape::ImplicitShape(std::shared_ptr<const Node> node)
  : Root(std::move(node))
{
}

ImplicitShape ImplicitShape::sphere(const Vec3& center, double radius)
{
  requirePositive(radius, "sphere", "radius");
  auto n = std::make_shared<Node>();
  n->Type = Kind::Sphere;
  n->Center = center;
  n->A = radius;
  return ImplicitShape(n);
}

ImplicitShape ImplicitShape::box(const Vec3& center, const Vec3& halfSize, double rounding)
{
  for (double h : halfSize)
  {
    requirePositive(h, "box", "each half size");
  }
  if (rounding < 0.0 || rounding >= std::min({ halfSize[0], halfSize[1], halfSize[2] }))
  {
    throw Error("box", "rounding must be in [0, smallest half size)");
  }
  auto n = std::make_shared<Node>();
  n->Type = Kind::Box;
  n->Center = center;
  n->Size = halfSize;
  n->A = rounding;
  return ImplicitShape(n);
}

ImplicitShape ImplicitShape::torus(const Vec3& center, double major, double minor)
{
  requirePositive(major, "torus", "major radius");
  requirePositive(minor, "torus", "minor radius");
  if (minor >= major)
  {
    throw Error("torus", "the minor radius must be smaller than the major radius");
  }
  auto n = std::make_shared<Node>();
  n->Type = Kind::Torus;
  n->Center = center;
  n->A = major;
  n->B = minor;
  return ImplicitShape(n);
}

ImplicitShape ImplicitShape::cylinder(const Vec3& center, double radius, double height)
{
  requirePositive(radius, "cylinder", "radius");
  requirePositive(height, "cylinder", "height");
  auto n = std::make_shared<Node>();
  n->Type = Kind::Cylinder;
  n->Center = center;
  n->A = radius;
  n->B = height;
  return ImplicitShape(n);
}

ImplicitShape ImplicitShape::halfSpace(const Vec3& normal, double offset)
{
  const double len = norm(normal);
  if (!(len > 0.0) || !std::isfinite(offset))
  {
    throw Error("half_space", "needs a non-zero normal and a finite offset");
  }
  auto n = std::make_shared<Node>();
  n->Type = Kind::HalfSpace;
  n->Size = normalized(normal);
  n->A = offset / len;
  return ImplicitShape(n);
}

ImplicitShape ImplicitShape::combine(Kind kind,
  const ImplicitShape& a,
  const ImplicitShape& b,
  double blend)
{
  if (kind == Kind::SmoothUnion || kind == Kind::SmoothIntersection ||
      kind == Kind::SmoothDifference)
  {
    requirePositive(blend, "smooth blend", "blend");
  }
  else if (kind != Kind::Union && kind != Kind::Intersection && kind != Kind::Difference)
  {
    throw Error("implicit shape", "combine needs an operation kind");
  }
  auto n = std::make_shared<Node>();
  n->Type = kind;
  n->A = blend;
  n->Left = a.Root;
  n->Right = b.Root;
  return ImplicitShape(n);
}

ImplicitShape::Kind ImplicitShape::kind() const
{
  return this->Root->Type;
}

double ImplicitShape::value(const Vec3& p) const
{
  const Node& n = *this->Root;
  switch (n.Type)
  {
    case Kind::Sphere:
      return norm(sub(p, n.Center)) - n.A;
    case Kind::Box:
    {
      // Quilez's exact box distance, shrunk by the rounding radius.
      double outside = 0.0;
      double inside = -Inf;
      for (int k = 0; k < 3; ++k)
      {
        const double q = std::abs(p[static_cast<size_t>(k)] - n.Center[static_cast<size_t>(k)]) -
                         (n.Size[static_cast<size_t>(k)] - n.A);
        outside += q > 0 ? q * q : 0.0;
        inside = std::max(inside, q);
      }
      return std::sqrt(outside) + std::min(inside, 0.0) - n.A;
    }
    case Kind::Torus:
    {
      const Vec3 d = sub(p, n.Center);
      const double ring = std::hypot(d[0], d[1]) - n.A;
      return std::hypot(ring, d[2]) - n.B;
    }
    case Kind::Cylinder:
    {
      const Vec3 d = sub(p, n.Center);
      const double qr = std::hypot(d[0], d[1]) - n.A;
      const double qz = std::abs(d[2]) - n.B / 2.0;
      return std::min(std::max(qr, qz), 0.0) + std::hypot(std::max(qr, 0.0), std::max(qz, 0.0));
    }
    case Kind::HalfSpace:
      return dot(n.Size, p) - n.A;
    default:
      break;
  }
  const double a = ImplicitShape(n.Left).value(p);
  const double b = ImplicitShape(n.Right).value(p);
  switch (n.Type)
  {
    case Kind::Union:
      return std::min(a, b);
    case Kind::Intersection:
      return std::max(a, b);
    case Kind::Difference:
      return std::max(a, -b);
    case Kind::SmoothUnion:
      return smoothMin(a, b, n.A);
    case Kind::SmoothIntersection:
      return -smoothMin(-a, -b, n.A);
    case Kind::SmoothDifference:
      return -smoothMin(-a, b, n.A);
    default:
      return a;
  }
}

Vec3 ImplicitShape::gradient(const Vec3& p, double h) const
{
  Vec3 g;
  for (size_t k = 0; k < 3; ++k)
  {
    Vec3 lo = p, hi = p;
    lo[k] -= h;
    hi[k] += h;
    g[k] = (this->value(hi) - this->value(lo)) / (2.0 * h);
  }
  return g;
}

std::array<double, 6> ImplicitShape::bounds() const
{
  const Node& n = *this->Root;
  auto around = [&](double rx, double ry, double rz) -> std::array<double, 6>
  {
    return { n.Center[0] - rx,
      n.Center[0] + rx,
      n.Center[1] - ry,
      n.Center[1] + ry,
      n.Center[2] - rz,
      n.Center[2] + rz };
  };
  switch (n.Type)
  {
    case Kind::Sphere:
      return around(n.A, n.A, n.A);
    case Kind::Box:
      return around(n.Size[0], n.Size[1], n.Size[2]);
    case Kind::Torus:
      return around(n.A + n.B, n.A + n.B, n.B);
    case Kind::Cylinder:
      return around(n.A, n.A, n.B / 2.0);
    case Kind::HalfSpace:
      return { -Inf, Inf, -Inf, Inf, -Inf, Inf };
    default:
      break;
  }
  const auto a = ImplicitShape(n.Left).bounds();
  const auto b = ImplicitShape(n.Right).bounds();
  std::array<double, 6> r = a;
  const bool grow = n.Type == Kind::Union || n.Type == Kind::SmoothUnion;
  const bool shrink = n.Type == Kind::Intersection || n.Type == Kind::SmoothIntersection;
  for (size_t k = 0; k < 3; ++k)
  {
    if (grow)
    {
      r[2 * k] = std::min(a[2 * k], b[2 * k]);
      r[2 * k + 1] = std::max(a[2 * k + 1], b[2 * k + 1]);
    }
    else if (shrink)
    {
      r[2 * k] = std::max(a[2 * k], b[2 * k]);
      r[2 * k + 1] = std::min(a[2 * k + 1], b[2 * k + 1]);
    }
    // Smooth blends fill in up to k/4 beyond the hard result: widen by the blend radius.
    if (n.Type == Kind::SmoothUnion || n.Type == Kind::SmoothDifference ||
        n.Type == Kind::SmoothIntersection)
    {
      r[2 * k] -= n.A;
      r[2 * k + 1] += n.A;
    }
  }
  return r;
}

namespace
{
std::string join(const std::string& where, const std::string& key)
{
  return where + (!where.empty() && where.back() == '/' ? "" : "/") + key;
}

Vec3 vec3(const nlohmann::json& j, const std::string& where, const Vec3& fallback)
{
  if (j.is_null())
  {
    return fallback;
  }
  if (!j.is_array() || j.size() != 3 || !j[0].is_number() || !j[1].is_number() || !j[2].is_number())
  {
    throw Error(where, "must be [x, y, z]");
  }
  return { j[0].get<double>(), j[1].get<double>(), j[2].get<double>() };
}

double number(const nlohmann::json& o, const char* key, const std::string& where)
{
  if (!o.contains(key) || !o[key].is_number())
  {
    throw Error(join(where, key), "missing or not a number");
  }
  return o[key].get<double>();
}

ImplicitShape parseNode(const nlohmann::json& j, const std::string& where)
{
  if (!j.is_object())
  {
    throw Error(where, "must be an object");
  }
  try
  {
    if (j.contains("primitive"))
    {
      const std::string p = j["primitive"].is_string() ? j["primitive"].get<std::string>() : "";
      const Vec3 c = vec3(j.value("center", nlohmann::json()), join(where, "center"), { 0, 0, 0 });
      if (p == "sphere")
      {
        return ImplicitShape::sphere(c, number(j, "radius", where));
      }
      if (p == "box")
      {
        Vec3 half;
        if (j.contains("half_size"))
        {
          half = vec3(j["half_size"], join(where, "half_size"), { 1, 1, 1 });
        }
        else
        {
          const Vec3 size =
            vec3(j.value("size", nlohmann::json()), join(where, "size"), { 1, 1, 1 });
          half = { size[0] / 2, size[1] / 2, size[2] / 2 };
        }
        return ImplicitShape::box(c, half, j.value("rounding", 0.0));
      }
      if (p == "torus")
      {
        return ImplicitShape::torus(c, number(j, "major", where), number(j, "minor", where));
      }
      if (p == "cylinder")
      {
        return ImplicitShape::cylinder(c, number(j, "radius", where), number(j, "height", where));
      }
      if (p == "half_space")
      {
        return ImplicitShape::halfSpace(
          vec3(j.value("normal", nlohmann::json()), join(where, "normal"), { 0, 0, 1 }),
          j.value("offset", 0.0));
      }
      throw Error(
        join(where, "primitive"), "unknown primitive (sphere, box, torus, cylinder, half_space)");
    }
    if (j.contains("op"))
    {
      const std::string op = j["op"].is_string() ? j["op"].get<std::string>() : "";
      ImplicitShape::Kind kind;
      if (op == "union")
      {
        kind = ImplicitShape::Kind::Union;
      }
      else if (op == "intersection")
      {
        kind = ImplicitShape::Kind::Intersection;
      }
      else if (op == "difference")
      {
        kind = ImplicitShape::Kind::Difference;
      }
      else if (op == "smooth_union")
      {
        kind = ImplicitShape::Kind::SmoothUnion;
      }
      else if (op == "smooth_intersection")
      {
        kind = ImplicitShape::Kind::SmoothIntersection;
      }
      else if (op == "smooth_difference")
      {
        kind = ImplicitShape::Kind::SmoothDifference;
      }
      else
      {
        throw Error(join(where, "op"),
          "unknown operation (union, intersection, difference, smooth_union, "
          "smooth_intersection, smooth_difference)");
      }
      if (!j.contains("children") || !j["children"].is_array() || j["children"].size() != 2)
      {
        throw Error(join(where, "children"), "an operation needs exactly two children");
      }
      const double blend = j.value("blend", 0.0);
      return ImplicitShape::combine(kind,
        parseNode(j["children"][0], join(where, "children/0")),
        parseNode(j["children"][1], join(where, "children/1")),
        blend);
    }
  }
  catch (const nlohmann::json::exception& e)
  {
    throw Error(where, std::string("bad value: ") + e.what());
  }
  catch (const Error& e)
  {
    if (e.subject().rfind(where, 0) == 0)
    {
      throw;
    }
    throw Error(where, e.what()); // a constructor's check: add the JSON path
  }
  throw Error(where, "expected \"primitive\" or \"op\"");
}
} // namespace

ImplicitShape ImplicitShape::parse(const std::string& jsonText, const std::string& subject)
{
  nlohmann::json root;
  try
  {
    root = nlohmann::json::parse(jsonText);
  }
  catch (const nlohmann::json::parse_error& e)
  {
    throw Error(subject, std::string("invalid JSON: ") + e.what());
  }
  return parseNode(root, subject + ": at /");
}

vtkSmartPointer<vtkImageData> sampleImplicitShape(const ImplicitShape& shape,
  const std::array<double, 6>& bounds,
  int resolution)
{
  if (resolution < 2 || resolution > 1024)
  {
    throw Error("implicit shape", "resolution must be 2..1024, got " + std::to_string(resolution));
  }
  double longest = 0.0;
  for (size_t k = 0; k < 3; ++k)
  {
    const double extent = bounds[2 * k + 1] - bounds[2 * k];
    if (!std::isfinite(extent) || !(extent > 0.0))
    {
      throw Error("implicit shape", "sampling bounds must be finite with min < max");
    }
    longest = std::max(longest, extent);
  }
  const double h = longest / resolution;
  int dims[3];
  for (size_t k = 0; k < 3; ++k)
  {
    dims[k] = std::max(2, static_cast<int>(std::ceil((bounds[2 * k + 1] - bounds[2 * k]) / h)) + 1);
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims);
  image->SetSpacing(h, h, h);
  image->SetOrigin(bounds[0], bounds[2], bounds[4]);
  vtkNew<vtkFloatArray> values;
  values->SetName("f");
  values->SetNumberOfValues(static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2]);
  // Values within a thousandth of a cell of zero are pushed off it: a surface through a grid
  // point would make several edge intersections coincide (degenerate triangles).
  const double eps = 1e-3 * h;
  vtkIdType id = 0;
  for (int z = 0; z < dims[2]; ++z)
  {
    for (int y = 0; y < dims[1]; ++y)
    {
      for (int x = 0; x < dims[0]; ++x)
      {
        const Vec3 p{ bounds[0] + x * h, bounds[2] + y * h, bounds[4] + z * h };
        const double f = shape.value(p);
        values->SetValue(id++, static_cast<float>(std::abs(f) < eps ? (f < 0 ? -eps : eps) : f));
      }
    }
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

vtkSmartPointer<vtkPolyData> contourImplicitShape(const ImplicitShape& shape,
  int resolution,
  const std::array<double, 6>* bounds)
{
  std::array<double, 6> box;
  if (bounds)
  {
    box = *bounds;
  }
  else
  {
    box = shape.bounds();
    double longest = 0.0;
    for (size_t k = 0; k < 3; ++k)
    {
      if (!std::isfinite(box[2 * k]) || !std::isfinite(box[2 * k + 1]))
      {
        throw Error("implicit shape", "the shape is unbounded: give sampling bounds");
      }
      if (box[2 * k + 1] <= box[2 * k])
      {
        throw Error("implicit shape", "the shape is empty (its bounds have no volume)");
      }
      longest = std::max(longest, box[2 * k + 1] - box[2 * k]);
    }
    // Two cells of margin so the surface never touches the grid's faces.
    const double margin = 2.0 * longest / std::max(1, resolution - 4);
    for (size_t k = 0; k < 3; ++k)
    {
      box[2 * k] -= margin;
      box[2 * k + 1] += margin;
    }
  }
  auto image = sampleImplicitShape(shape, box, resolution);
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(image);
  contour->SetValue(0, 0.0);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  contour->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->ShallowCopy(contour->GetOutput());
  if (mesh->GetNumberOfPolys() == 0)
  {
    return mesh;
  }
  // Outward orientation: f < 0 inside, so the volume must come out positive.
  if (measureMesh(mesh).Volume < 0.0)
  {
    vtkNew<vtkCellArray> flipped;
    auto iter = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
    vtkNew<vtkIdList> ids;
    for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
    {
      iter->GetCurrentCell(ids);
      const vtkIdType n = ids->GetNumberOfIds();
      flipped->InsertNextCell(static_cast<int>(n));
      for (vtkIdType k = n - 1; k >= 0; --k)
      {
        flipped->InsertCellPoint(ids->GetId(k));
      }
    }
    mesh->SetPolys(flipped);
  }
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(mesh->GetNumberOfPoints());
  const double h = image->GetSpacing()[0] * 1e-3;
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    Vec3 p;
    mesh->GetPoint(i, p.data());
    const Vec3 g = normalized(shape.gradient(p, h));
    normals->SetTuple3(i, g[0], g[1], g[2]);
  }
  mesh->GetPointData()->SetNormals(normals);
  return mesh;
}
} // namespace parallax
