// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxSplineSurface.h"

#include "pxError.h"
#include "pxVectorMath.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace parallax
{
namespace
{
Vec3 lerp(const Vec3& a, const Vec3& b, double t)
{
  return { a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2]) };
}

Vec3 scaled(const Vec3& a, double s)
{
  return { a[0] * s, a[1] * s, a[2] * s };
}

/** de Casteljau on points (consumed): the curve point and its derivative at t. */
void deCasteljauDerivative(std::vector<Vec3>& b, double t, Vec3& point, Vec3& derivative)
{
  const size_t n = b.size() - 1; // degree
  if (n == 0)
  {
    point = b[0];
    derivative = { 0.0, 0.0, 0.0 };
    return;
  }
  for (size_t level = 1; level < n; ++level)
  {
    for (size_t i = 0; i + level <= n; ++i)
    {
      b[i] = lerp(b[i], b[i + 1], t);
    }
  }
  // b[0], b[1] are the two points of the last-but-one level.
  derivative = scaled(sub(b[1], b[0]), static_cast<double>(n));
  point = lerp(b[0], b[1], t);
}

/** The knot vector of a B-spline direction with count control points. */
std::vector<double> knotVector(int count, int degree, bool clamped)
{
  std::vector<double> knots(static_cast<size_t>(count + degree + 1));
  for (int i = 0; i < static_cast<int>(knots.size()); ++i)
  {
    knots[static_cast<size_t>(i)] =
      clamped ? static_cast<double>(std::clamp(i - degree, 0, count - degree)) : i;
  }
  return knots;
}

/**
 * The degree+1 non-zero basis functions at parameter u in [0, 1] (mapped onto the valid knot
 * range) and their derivatives with respect to u; returns the index of the first one.
 */
int basis(const std::vector<double>& U,
  int count,
  int p,
  double u,
  std::vector<double>& N,
  std::vector<double>& dN)
{
  const double lo = U[static_cast<size_t>(p)];
  const double hi = U[static_cast<size_t>(count)];
  const double t = lo + std::clamp(u, 0.0, 1.0) * (hi - lo);
  int span = p;
  while (span < count - 1 && t >= U[static_cast<size_t>(span + 1)])
  {
    ++span;
  }
  auto funs = [&](int degree, std::vector<double>& out)
  {
    out.assign(static_cast<size_t>(degree + 1), 0.0);
    std::vector<double> left(static_cast<size_t>(degree + 1)),
      right(static_cast<size_t>(degree + 1));
    out[0] = 1.0;
    for (int j = 1; j <= degree; ++j)
    {
      left[static_cast<size_t>(j)] = t - U[static_cast<size_t>(span + 1 - j)];
      right[static_cast<size_t>(j)] = U[static_cast<size_t>(span + j)] - t;
      double saved = 0.0;
      for (int r = 0; r < j; ++r)
      {
        const double temp = out[static_cast<size_t>(r)] /
                            (right[static_cast<size_t>(r + 1)] + left[static_cast<size_t>(j - r)]);
        out[static_cast<size_t>(r)] = saved + right[static_cast<size_t>(r + 1)] * temp;
        saved = left[static_cast<size_t>(j - r)] * temp;
      }
      out[static_cast<size_t>(j)] = saved;
    }
  };
  funs(p, N);
  std::vector<double> lower;
  funs(p - 1, lower); // functions span-p+1 .. span of degree p-1
  dN.assign(static_cast<size_t>(p + 1), 0.0);
  for (int k = 0; k <= p; ++k)
  {
    const int j = span - p + k;
    double d = 0.0;
    if (k >= 1)
    {
      const double den = U[static_cast<size_t>(j + p)] - U[static_cast<size_t>(j)];
      d += den > 0 ? lower[static_cast<size_t>(k - 1)] / den : 0.0;
    }
    if (k <= p - 1)
    {
      const double den = U[static_cast<size_t>(j + p + 1)] - U[static_cast<size_t>(j + 1)];
      d -= den > 0 ? lower[static_cast<size_t>(k)] / den : 0.0;
    }
    dN[static_cast<size_t>(k)] = p * d * (hi - lo); // chain rule: dt/du = hi - lo
  }
  return span - p;
}

std::vector<SplinePatch> parseJson(const nlohmann::json& root, const std::string& subject)
{
  if (!root.is_object() || !root.contains("patches") || !root["patches"].is_array())
  {
    throw Error(subject, "expected an object with a \"patches\" array");
  }
  std::vector<SplinePatch> patches;
  for (size_t i = 0; i < root["patches"].size(); ++i)
  {
    const nlohmann::json& j = root["patches"][i];
    const std::string where = subject + ": at /patches/" + std::to_string(i);
    if (!j.is_object())
    {
      throw Error(where, "must be an object");
    }
    SplinePatch patch;
    const std::string type = j.value("type", std::string("bezier"));
    if (type == "bezier")
    {
      patch.Type = SplinePatch::Kind::Bezier;
    }
    else if (type == "bspline")
    {
      patch.Type = SplinePatch::Kind::BSpline;
    }
    else
    {
      throw Error(where + "/type", "unknown patch type '" + type + "' (bezier or bspline)");
    }
    try
    {
      patch.Rows = j.at("rows").get<int>();
      patch.Columns = j.at("columns").get<int>();
      patch.Degree = j.value("degree", 3);
      patch.Clamped = j.value("clamped", false);
      for (const auto& p : j.at("points"))
      {
        if (!p.is_array() || p.size() != 3)
        {
          throw Error(where + "/points", "each point must be [x, y, z]");
        }
        patch.Points.push_back({ p[0].get<double>(), p[1].get<double>(), p[2].get<double>() });
      }
    }
    catch (const nlohmann::json::exception& e)
    {
      throw Error(where, std::string("bad patch: ") + e.what());
    }
    patch.validate(where);
    patches.push_back(std::move(patch));
  }
  if (patches.empty())
  {
    throw Error(subject, "no patches");
  }
  return patches;
}

std::vector<SplinePatch> parseBpt(std::istream& in, const std::string& subject)
{
  long count = 0;
  if (!(in >> count) || count <= 0 || count > 1000000)
  {
    throw Error(subject, "expected the number of patches on the first line");
  }
  std::vector<SplinePatch> patches;
  for (long i = 0; i < count; ++i)
  {
    int n = 0, m = 0;
    const std::string where = subject + ": patch " + std::to_string(i + 1);
    if (!(in >> n >> m) || n < 1 || m < 1 || n > 32 || m > 32)
    {
      throw Error(where, "expected the degrees \"n m\" (1..32)");
    }
    SplinePatch patch;
    patch.Rows = n + 1;
    patch.Columns = m + 1;
    for (int k = 0; k < patch.Rows * patch.Columns; ++k)
    {
      Vec3 p;
      if (!(in >> p[0] >> p[1] >> p[2]))
      {
        throw Error(where,
          "truncated: expected " + std::to_string(patch.Rows * patch.Columns) +
            " control points, got " + std::to_string(k));
      }
      patch.Points.push_back(p);
    }
    patch.validate(where);
    patches.push_back(std::move(patch));
  }
  return patches;
}
} // namespace

void SplinePatch::validate(const std::string& subject) const
{
  if (this->Rows < 2 || this->Columns < 2)
  {
    throw Error(subject, "a patch needs at least 2 x 2 control points");
  }
  if (this->Points.size() != static_cast<size_t>(this->Rows) * static_cast<size_t>(this->Columns))
  {
    throw Error(subject,
      "expected rows x columns = " + std::to_string(this->Rows * this->Columns) +
        " control points, got " + std::to_string(this->Points.size()));
  }
  for (const Vec3& p : this->Points)
  {
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      throw Error(subject, "a control point has a non-finite coordinate");
    }
  }
  if (this->Type == Kind::BSpline)
  {
    if (this->Degree < 1 || this->Degree > 10)
    {
      throw Error(subject, "B-spline degree must be 1..10");
    }
    if (this->Rows < this->Degree + 1 || this->Columns < this->Degree + 1)
    {
      throw Error(subject,
        "a B-spline of degree " + std::to_string(this->Degree) + " needs at least " +
          std::to_string(this->Degree + 1) + " x " + std::to_string(this->Degree + 1) +
          " control points");
    }
  }
}

void SplinePatch::evaluate(double u, double v, Vec3& position, Vec3& du, Vec3& dv) const
{
  if (this->Type == Kind::Bezier)
  {
    std::vector<Vec3> rows(static_cast<size_t>(this->Rows));
    std::vector<Vec3> rowDerivatives(static_cast<size_t>(this->Rows));
    std::vector<Vec3> scratch;
    for (int r = 0; r < this->Rows; ++r)
    {
      scratch.assign(
        this->Points.begin() + r * this->Columns, this->Points.begin() + (r + 1) * this->Columns);
      deCasteljauDerivative(
        scratch, v, rows[static_cast<size_t>(r)], rowDerivatives[static_cast<size_t>(r)]);
    }
    Vec3 unused;
    deCasteljauDerivative(rowDerivatives, u, dv, unused);
    deCasteljauDerivative(rows, u, position, du);
    return;
  }
  const int p = this->Degree;
  std::vector<double> Nu, dNu, Nv, dNv;
  const int iu = basis(knotVector(this->Rows, p, this->Clamped), this->Rows, p, u, Nu, dNu);
  const int iv = basis(knotVector(this->Columns, p, this->Clamped), this->Columns, p, v, Nv, dNv);
  position = du = dv = { 0.0, 0.0, 0.0 };
  for (int a = 0; a <= p; ++a)
  {
    for (int b = 0; b <= p; ++b)
    {
      const Vec3& P = this->Points[static_cast<size_t>((iu + a) * this->Columns + (iv + b))];
      const double w = Nu[static_cast<size_t>(a)] * Nv[static_cast<size_t>(b)];
      const double wu = dNu[static_cast<size_t>(a)] * Nv[static_cast<size_t>(b)];
      const double wv = Nu[static_cast<size_t>(a)] * dNv[static_cast<size_t>(b)];
      for (int k = 0; k < 3; ++k)
      {
        position[static_cast<size_t>(k)] += w * P[static_cast<size_t>(k)];
        du[static_cast<size_t>(k)] += wu * P[static_cast<size_t>(k)];
        dv[static_cast<size_t>(k)] += wv * P[static_cast<size_t>(k)];
      }
    }
  }
}

Vec3 SplinePatch::point(double u, double v) const
{
  Vec3 p, du, dv;
  this->evaluate(u, v, p, du, dv);
  return p;
}

Vec3 SplinePatch::normal(double u, double v) const
{
  Vec3 p, du, dv;
  this->evaluate(u, v, p, du, dv);
  Vec3 n = cross(du, dv);
  // A collapsed edge (all control points of a boundary row at one point, the teapot's lid
  // and bottom) has du x dv = 0 there: take the limit from just inside the patch.
  for (double step : { 1e-7, 1e-5, 1e-3 })
  {
    if (norm(n) > 1e-12 * (1.0 + norm(du) * norm(dv)))
    {
      break;
    }
    const double uu = u < 0.5 ? u + step : u - step;
    const double vv = v < 0.5 ? v + step : v - step;
    this->evaluate(uu, vv, p, du, dv);
    n = cross(du, dv);
  }
  return normalized(n);
}

Vec3 deCasteljau(std::vector<Vec3> points, double t)
{
  if (points.empty())
  {
    throw Error("de Casteljau", "no control points");
  }
  Vec3 p, d;
  deCasteljauDerivative(points, t, p, d);
  return p;
}

vtkSmartPointer<vtkPolyData> tessellatePatches(const std::vector<SplinePatch>& patches,
  int resolution)
{
  if (resolution < 1 || resolution > 4096)
  {
    throw Error(
      "spline tessellation", "resolution must be 1..4096, got " + std::to_string(resolution));
  }
  const vtkIdType perPatch = static_cast<vtkIdType>(resolution + 1) * (resolution + 1);
  const vtkIdType nPoints = perPatch * static_cast<vtkIdType>(patches.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nPoints);
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(nPoints);
  vtkNew<vtkFloatArray> tcoords;
  tcoords->SetName("TextureCoordinates");
  tcoords->SetNumberOfComponents(2);
  tcoords->SetNumberOfTuples(nPoints);
  vtkNew<vtkCellArray> triangles;
  triangles->AllocateExact(2 * resolution * resolution * static_cast<vtkIdType>(patches.size()),
    6 * resolution * resolution * static_cast<vtkIdType>(patches.size()));
  vtkNew<vtkIntArray> patchIds;
  patchIds->SetName("PatchId");

  vtkIdType base = 0;
  for (size_t pi = 0; pi < patches.size(); ++pi)
  {
    const SplinePatch& patch = patches[pi];
    patch.validate("patch " + std::to_string(pi));
    for (int i = 0; i <= resolution; ++i)
    {
      const double u = static_cast<double>(i) / resolution;
      for (int j = 0; j <= resolution; ++j)
      {
        const double v = static_cast<double>(j) / resolution;
        const vtkIdType id = base + i * (resolution + 1) + j;
        const Vec3 p = patch.point(u, v);
        const Vec3 n = patch.normal(u, v);
        points->SetPoint(id, p.data());
        normals->SetTuple3(id, n[0], n[1], n[2]);
        tcoords->SetTuple2(id, u, v);
      }
    }
    for (int i = 0; i < resolution; ++i)
    {
      for (int j = 0; j < resolution; ++j)
      {
        const vtkIdType a = base + i * (resolution + 1) + j;
        const vtkIdType b = a + (resolution + 1); // u + 1
        const vtkIdType c = b + 1;                // u + 1, v + 1
        const vtkIdType d = a + 1;                // v + 1
        const vtkIdType t1[3] = { a, b, c };
        const vtkIdType t2[3] = { a, c, d };
        triangles->InsertNextCell(3, t1);
        triangles->InsertNextCell(3, t2);
        patchIds->InsertNextValue(static_cast<int>(pi));
        patchIds->InsertNextValue(static_cast<int>(pi));
      }
    }
    base += perPatch;
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(triangles);
  mesh->GetPointData()->SetNormals(normals);
  mesh->GetPointData()->SetTCoords(tcoords);
  mesh->GetCellData()->AddArray(patchIds);
  return mesh;
}

std::vector<SplinePatch> readSplinePatches(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
  {
    throw Error(path, "cannot open the file");
  }
  std::string ext = path.size() >= 5 ? path.substr(path.size() - 5) : path;
  std::transform(ext.begin(),
    ext.end(),
    ext.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".json")
  {
    std::stringstream text;
    text << in.rdbuf();
    return parseSplineJson(text.str(), path);
  }
  if (ext.size() >= 4 && ext.substr(ext.size() - 4) == ".bpt")
  {
    return parseBpt(in, path);
  }
  throw Error(path, "unsupported patch file type (expected .bpt or .json)");
}

std::vector<SplinePatch> parseSplineJson(const std::string& text, const std::string& subject)
{
  nlohmann::json root;
  try
  {
    root = nlohmann::json::parse(text);
  }
  catch (const nlohmann::json::parse_error& e)
  {
    throw Error(subject, std::string("invalid JSON: ") + e.what());
  }
  return parseJson(root, subject);
}

std::string formatBpt(const std::vector<SplinePatch>& patches)
{
  std::ostringstream out;
  out << std::setprecision(17) << patches.size() << "\n";
  for (const SplinePatch& patch : patches)
  {
    if (patch.Type != SplinePatch::Kind::Bezier)
    {
      throw Error("bpt", "the .bpt format holds Bezier patches only");
    }
    out << patch.Rows - 1 << " " << patch.Columns - 1 << "\n";
    for (const Vec3& p : patch.Points)
    {
      out << p[0] << " " << p[1] << " " << p[2] << "\n";
    }
  }
  return out.str();
}
} // namespace parallax
