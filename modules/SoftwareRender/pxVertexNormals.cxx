// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxVertexNormals.h"

#include "vtkPxVertexNormals.h"

#include "pxError.h"
#include "pxFilterRegistry.h"

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace parallax
{
namespace
{
using Mesh = OpenMesh::PolyMesh_ArrayKernelT<>;
using V3 = std::array<double, 3>;

V3 sub(const V3& a, const V3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}

double dot(const V3& a, const V3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

double norm(const V3& a)
{
  return std::sqrt(dot(a, a));
}

/** One input polygon: its corners (input point ids), its OpenMesh face, its normal. */
struct Face
{
  std::vector<vtkIdType> Corners;
  vtkIdType SourceCell = 0;
  Mesh::FaceHandle Handle;
  V3 Normal{ 0, 0, 0 }; // unit, or zero when degenerate
  double Area = 0.0;
  std::vector<vtkIdType> Output; // output point id per corner
};

/** Unit normal and area of a polygon (Newell's method, exact for planar polygons). */
void newell(vtkPoints* points, Face& f)
{
  V3 n{ 0, 0, 0 };
  const std::size_t k = f.Corners.size();
  for (std::size_t i = 0; i < k; ++i)
  {
    V3 a, b;
    points->GetPoint(f.Corners[i], a.data());
    points->GetPoint(f.Corners[(i + 1) % k], b.data());
    n[0] += (a[1] - b[1]) * (a[2] + b[2]);
    n[1] += (a[2] - b[2]) * (a[0] + b[0]);
    n[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  const double l = norm(n);
  f.Area = 0.5 * l;
  if (l > 0.0)
  {
    f.Normal = { n[0] / l, n[1] / l, n[2] / l };
  }
}

/** Interior angle of face f at its corner i. */
double cornerAngle(vtkPoints* points, const Face& f, std::size_t i)
{
  const std::size_t k = f.Corners.size();
  V3 p, a, b;
  points->GetPoint(f.Corners[i], p.data());
  points->GetPoint(f.Corners[(i + k - 1) % k], a.data());
  points->GetPoint(f.Corners[(i + 1) % k], b.data());
  const V3 u = sub(a, p), v = sub(b, p);
  const double lu = norm(u), lv = norm(v);
  if (lu <= 0.0 || lv <= 0.0)
  {
    return 0.0;
  }
  return std::acos(std::clamp(dot(u, v) / (lu * lv), -1.0, 1.0));
}
} // namespace

bool VertexNormals::parseWeighting(const std::string& text, Weighting& out)
{
  if (text == "unweighted")
  {
    out = Weighting::Unweighted;
  }
  else if (text == "area")
  {
    out = Weighting::Area;
  }
  else if (text == "angle")
  {
    out = Weighting::Angle;
  }
  else
  {
    return false;
  }
  return true;
}

const char* VertexNormals::weightingName(Weighting w)
{
  switch (w)
  {
    case Weighting::Unweighted:
      return "unweighted";
    case Weighting::Area:
      return "area";
    default:
      return "angle";
  }
}

vtkSmartPointer<vtkPolyData> VertexNormals::compute(vtkPolyData* input) const
{
  if (!input)
  {
    throw Error("vertex-normals", "no input surface");
  }
  if (!(this->FeatureAngle >= 0.0 && this->FeatureAngle <= 180.0))
  {
    throw Error("vertex-normals", "the feature angle must be between 0 and 180 degrees");
  }
  this->Split = 0;
  auto output = vtkSmartPointer<vtkPolyData>::New();
  vtkPoints* points = input->GetPoints();
  const vtkIdType np = points ? points->GetNumberOfPoints() : 0;
  if (np == 0)
  {
    return output;
  }

  // The polygons, in VTK's cell order (vertices, lines, polygons, strips): strips as triangles.
  std::vector<Face> faces;
  const vtkIdType firstPoly = input->GetNumberOfVerts() + input->GetNumberOfLines();
  {
    vtkIdType cell = firstPoly;
    auto it = vtk::TakeSmartPointer(input->GetPolys()->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++cell)
    {
      vtkIdType n = 0;
      const vtkIdType* ids = nullptr;
      it->GetCurrentCell(n, ids);
      Face f;
      f.Corners.assign(ids, ids + n);
      f.SourceCell = cell;
      faces.push_back(std::move(f));
    }
    auto strips = vtk::TakeSmartPointer(input->GetStrips()->NewIterator());
    for (strips->GoToFirstCell(); !strips->IsDoneWithTraversal(); strips->GoToNextCell(), ++cell)
    {
      vtkIdType n = 0;
      const vtkIdType* ids = nullptr;
      strips->GetCurrentCell(n, ids);
      for (vtkIdType i = 0; i + 2 < n; ++i)
      {
        Face f;
        // Every second triangle of a strip is reversed to keep the orientation.
        if (i % 2 == 0)
        {
          f.Corners = { ids[i], ids[i + 1], ids[i + 2] };
        }
        else
        {
          f.Corners = { ids[i + 1], ids[i], ids[i + 2] };
        }
        f.SourceCell = cell;
        faces.push_back(std::move(f));
      }
    }
  }
  for (Face& f : faces)
  {
    for (vtkIdType id : f.Corners)
    {
      if (id < 0 || id >= np)
      {
        throw Error("vertex-normals",
          "cell " + std::to_string(f.SourceCell) + " refers to point " + std::to_string(id) +
            " of " + std::to_string(np));
      }
    }
    newell(points, f);
  }

  // The topology in OpenMesh. Vertex handle i is input point i; polygons OpenMesh rejects
  // (non-manifold) get vertices of their own, mapped back through Origin.
  Mesh mesh;
  std::vector<vtkIdType> origin;
  origin.reserve(static_cast<std::size_t>(np));
  for (vtkIdType i = 0; i < np; ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    mesh.add_vertex(
      Mesh::Point(static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])));
    origin.push_back(i);
  }
  std::vector<int> faceOf; // OpenMesh face index -> index into faces
  const bool wasEnabled = omerr().is_enabled();
  omerr().disable(); // "complex edge" messages: handled below
  for (std::size_t fi = 0; fi < faces.size(); ++fi)
  {
    Face& f = faces[fi];
    std::vector<vtkIdType> distinct = f.Corners;
    std::sort(distinct.begin(), distinct.end());
    if (f.Corners.size() < 3 ||
        std::adjacent_find(distinct.begin(), distinct.end()) != distinct.end())
    {
      continue; // repeated corners: no valid polygon for OpenMesh, keeps its ids
    }
    std::vector<Mesh::VertexHandle> corners;
    for (vtkIdType id : f.Corners)
    {
      corners.push_back(Mesh::VertexHandle(static_cast<int>(id)));
    }
    f.Handle = mesh.add_face(corners);
    if (!f.Handle.is_valid())
    {
      corners.clear();
      for (vtkIdType id : f.Corners)
      {
        const auto p = mesh.point(Mesh::VertexHandle(static_cast<int>(id)));
        corners.push_back(mesh.add_vertex(p));
        origin.push_back(id);
      }
      f.Handle = mesh.add_face(corners);
    }
    if (f.Handle.is_valid())
    {
      if (faceOf.size() <= static_cast<std::size_t>(f.Handle.idx()))
      {
        faceOf.resize(static_cast<std::size_t>(f.Handle.idx()) + 1, -1);
      }
      faceOf[static_cast<std::size_t>(f.Handle.idx())] = static_cast<int>(fi);
      f.Output.assign(f.Corners.size(), -1);
    }
  }
  if (wasEnabled)
  {
    omerr().enable();
  }

  // Output points: the input's, then the copies made for split vertices.
  vtkNew<vtkPoints> outPoints;
  outPoints->SetDataType(points->GetDataType());
  outPoints->DeepCopy(points);
  std::vector<V3> normal(static_cast<std::size_t>(np), V3{ 0, 0, 0 });
  std::vector<vtkIdType> copyOf; // for output points past np: the input point
  const double cosFeature = std::cos(this->FeatureAngle * M_PI / 180.0);
  const bool splitting = this->FeatureAngle < 180.0;
  std::vector<bool> used(static_cast<std::size_t>(np), false);

  for (const Mesh::VertexHandle v : mesh.vertices())
  {
    if (mesh.is_isolated(v))
    {
      continue;
    }
    // The ring of outgoing half-edges h_i, counter-clockwise; the face left of h_i lies
    // between h_i and h_{i+1} = opposite(prev(h_i)). (For a boundary vertex OpenMesh starts
    // at the boundary half-edge.)
    std::vector<Mesh::HalfedgeHandle> ring;
    const Mesh::HalfedgeHandle start = mesh.halfedge_handle(v);
    Mesh::HalfedgeHandle h = start;
    do
    {
      ring.push_back(h);
      h = mesh.opposite_halfedge_handle(mesh.prev_halfedge_handle(h));
    } while (h != start && ring.size() <= mesh.n_halfedges());
    const std::size_t k = ring.size();
    std::vector<int> face(k, -1);
    for (std::size_t i = 0; i < k; ++i)
    {
      const Mesh::FaceHandle fh = mesh.face_handle(ring[i]);
      face[i] = fh.is_valid() ? faceOf[static_cast<std::size_t>(fh.idx())] : -1;
    }
    // Edge h_i separates face[i-1] and face[i]: a cut at a boundary or a sharp edge.
    std::vector<bool> cut(k, false);
    bool anyCut = false;
    for (std::size_t i = 0; i < k; ++i)
    {
      const int a = face[(i + k - 1) % k], b = face[i];
      if (a < 0 || b < 0)
      {
        cut[i] = true;
      }
      else if (splitting)
      {
        const V3& na = faces[static_cast<std::size_t>(a)].Normal;
        const V3& nb = faces[static_cast<std::size_t>(b)].Normal;
        cut[i] = dot(na, na) > 0.0 && dot(nb, nb) > 0.0 && dot(na, nb) < cosFeature;
      }
      anyCut = anyCut || cut[i];
    }
    // Runs of faces between cuts; without cuts the whole ring is one run.
    std::size_t first = 0;
    if (anyCut)
    {
      while (!cut[first])
      {
        ++first;
      }
    }
    const vtkIdType point = origin[static_cast<std::size_t>(v.idx())];
    std::vector<std::vector<int>> runs;
    for (std::size_t s = 0; s < k; ++s)
    {
      const std::size_t i = (first + s) % k;
      if (s == 0 || cut[i])
      {
        runs.emplace_back();
      }
      if (face[i] >= 0)
      {
        runs.back().push_back(face[i]);
      }
    }
    runs.erase(
      std::remove_if(runs.begin(), runs.end(), [](const std::vector<int>& r) { return r.empty(); }),
      runs.end());
    int copies = 0;
    for (const std::vector<int>& run : runs)
    {
      V3 sum{ 0, 0, 0 };
      std::vector<std::pair<int, std::size_t>> corners; // (face, corner index)
      for (int fi : run)
      {
        const Face& f = faces[static_cast<std::size_t>(fi)];
        // The corner of f at v (by the input point: a copied face has copied vertices).
        std::size_t c = 0;
        while (c < f.Corners.size() && f.Corners[c] != point)
        {
          ++c;
        }
        corners.emplace_back(fi, c);
        double w = 1.0;
        if (this->Weights == Weighting::Area)
        {
          w = f.Area;
        }
        else if (this->Weights == Weighting::Angle)
        {
          w = cornerAngle(points, f, c);
        }
        for (int d = 0; d < 3; ++d)
        {
          sum[static_cast<std::size_t>(d)] += w * f.Normal[static_cast<std::size_t>(d)];
        }
      }
      const double l = norm(sum);
      const V3 n = l > 0.0 ? V3{ sum[0] / l, sum[1] / l, sum[2] / l } : V3{ 0, 0, 0 };
      vtkIdType id = point;
      if (used[static_cast<std::size_t>(point)])
      {
        double p[3];
        points->GetPoint(point, p);
        id = outPoints->InsertNextPoint(p);
        copyOf.push_back(point);
        normal.push_back(n);
        ++copies;
      }
      else
      {
        used[static_cast<std::size_t>(point)] = true;
        normal[static_cast<std::size_t>(point)] = n;
      }
      for (const auto& [fi, c] : corners)
      {
        faces[static_cast<std::size_t>(fi)].Output[c] = id;
      }
    }
    this->Split += copies > 0 ? 1 : 0;
  }

  // Point data (the copies take their input point's values), the normals, the polygons.
  output->SetPoints(outPoints);
  vtkPointData* inPD = input->GetPointData();
  vtkPointData* outPD = output->GetPointData();
  outPD->CopyNormalsOff();
  outPD->CopyAllocate(inPD, outPoints->GetNumberOfPoints());
  for (vtkIdType i = 0; i < np; ++i)
  {
    outPD->CopyData(inPD, i, i);
  }
  for (std::size_t i = 0; i < copyOf.size(); ++i)
  {
    outPD->CopyData(inPD, copyOf[i], np + static_cast<vtkIdType>(i));
  }
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(static_cast<vtkIdType>(normal.size()));
  for (std::size_t i = 0; i < normal.size(); ++i)
  {
    normals->SetTuple3(static_cast<vtkIdType>(i), normal[i][0], normal[i][1], normal[i][2]);
  }
  outPD->SetNormals(normals);

  vtkNew<vtkCellArray> polys;
  vtkCellData* inCD = input->GetCellData();
  vtkCellData* outCD = output->GetCellData();
  outCD->CopyNormalsOff();
  outCD->CopyAllocate(inCD, static_cast<vtkIdType>(faces.size()));
  for (const Face& f : faces)
  {
    std::vector<vtkIdType> ids = f.Corners;
    for (std::size_t c = 0; c < ids.size() && c < f.Output.size(); ++c)
    {
      if (f.Output[c] >= 0)
      {
        ids[c] = f.Output[c];
      }
    }
    const vtkIdType cell = polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    outCD->CopyData(inCD, f.SourceCell, cell);
  }
  output->SetPolys(polys);
  return output;
}

void VertexNormals::registerFilter(FilterRegistry& registry)
{
  FilterEntry e;
  e.Name = "vertex-normals";
  e.Label = "Vertex normals (OpenMesh)";
  e.Help = "Vertex normals as the average of the adjacent face normals (lecture III.2.2), "
           "unweighted, area- or angle-weighted, split at edges sharper than the feature angle";
  FilterProperty weighting;
  weighting.Name = "weighting";
  weighting.Label = "Weighting";
  weighting.Kind = FilterProperty::Type::Choice;
  weighting.Choices = { "unweighted", "area", "angle" };
  weighting.DefaultText = "angle";
  weighting.Help = "Weight of each face normal: 1, the face's area, or its angle at the vertex";
  e.Properties.push_back(weighting);
  FilterProperty feature;
  feature.Name = "feature_angle";
  feature.Label = "Feature angle";
  feature.Kind = FilterProperty::Type::Number;
  feature.Default = { 30.0 };
  feature.Minimum = 0.0;
  feature.Maximum = 180.0;
  feature.Help = "Degrees; edges sharper than this split the vertex normals (180: never)";
  e.Properties.push_back(feature);
  e.Create = [](const FilterParameters& p) -> vtkSmartPointer<vtkAlgorithm>
  {
    VertexNormals::Weighting w = VertexNormals::Weighting::Angle;
    const std::string text = p.string("weighting");
    if (!text.empty() && !VertexNormals::parseWeighting(text, w))
    {
      throw Error("vertex-normals", "unknown weighting '" + text + "'");
    }
    auto f = vtkSmartPointer<vtkPxVertexNormals>::New();
    f->SetWeighting(static_cast<int>(w));
    f->SetFeatureAngle(p.number("feature_angle", 30.0));
    return f;
  };
  registry.add(std::move(e));
}
} // namespace parallax
