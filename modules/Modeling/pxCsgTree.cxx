// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxCsgTree.h"

#include "pxError.h"
#include "pxImplicitShape.h"
#include "pxProceduralSources.h"
#include "pxReaderRegistry.h"
#include "pxReporter.h"
#include "pxTransform.h"

#include <vtkCubeSource.h>
#include <vtkCylinderSource.h>
#include <vtkDataObject.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSphereSource.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkTriangleFilter.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace parallax
{
struct CsgTree::Node
{
  enum class Kind
  {
    Operation,
    File,
    Sphere,
    Box,
    Cylinder,
    Source,
    Implicit
  };
  Kind Type = Kind::Operation;
  std::string Path; // JSON path, for errors
  BooleanOperation Operation = BooleanOperation::Union;
  std::shared_ptr<const Node> Left, Right;
  std::string File;
  double Center[3] = { 0, 0, 0 };
  double Size[3] = { 1, 1, 1 };
  double Radius = 1.0;
  double Height = 1.0;
  int Resolution = 32;
  std::string SourceName;                            // Kind::Source
  std::map<std::string, std::vector<double>> Params; // Kind::Source
  std::shared_ptr<const ImplicitShape> Shape;        // Kind::Implicit
  bool HasTransform = false;
  Transform Matrix;
};

namespace
{
using json = nlohmann::json;

std::string join(const std::string& where, const std::string& key)
{
  return where + (!where.empty() && where.back() == '/' ? "" : "/") + key;
}

void readVec3(const json& j, const char* key, const std::string& where, double out[3])
{
  if (!j.contains(key))
  {
    return;
  }
  const json& v = j[key];
  if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
  {
    throw Error(join(where, key), "must be [x, y, z]");
  }
  for (size_t k = 0; k < 3; ++k)
  {
    out[k] = v[k].get<double>();
  }
}

double readPositive(const json& j, const char* key, const std::string& where, double fallback)
{
  if (!j.contains(key))
  {
    return fallback;
  }
  if (!j[key].is_number() || !(j[key].get<double>() > 0.0))
  {
    throw Error(join(where, key), "must be a positive number");
  }
  return j[key].get<double>();
}

int readResolution(const json& j, const std::string& where, int fallback)
{
  if (!j.contains("resolution"))
  {
    return fallback;
  }
  if (!j["resolution"].is_number_integer() || j["resolution"].get<int>() < 3 ||
      j["resolution"].get<int>() > 4096)
  {
    throw Error(join(where, "resolution"), "must be an integer 3..4096");
  }
  return j["resolution"].get<int>();
}

std::shared_ptr<const CsgTree::Node> parseNode(const json& j,
  const std::string& where,
  const std::string& baseDirectory)
{
  using Node = CsgTree::Node;
  if (!j.is_object())
  {
    throw Error(where, "a CSG node must be an object");
  }
  auto node = std::make_shared<Node>();
  node->Path = where;
  const int kinds = (j.contains("op") ? 1 : 0) + (j.contains("file") ? 1 : 0) +
                    (j.contains("primitive") ? 1 : 0) + (j.contains("source") ? 1 : 0) +
                    (j.contains("implicit") ? 1 : 0);
  if (kinds != 1)
  {
    throw Error(where,
      "a CSG node needs exactly one of \"op\", \"file\", \"primitive\", \"source\" or "
      "\"implicit\"");
  }
  if (j.contains("op"))
  {
    if (!j["op"].is_string())
    {
      throw Error(join(where, "op"), "must be a string");
    }
    try
    {
      node->Operation = parseBooleanOperation(j["op"].get<std::string>());
    }
    catch (const Error& e)
    {
      throw Error(join(where, "op"), e.what());
    }
    if (!j.contains("children") || !j["children"].is_array() || j["children"].size() != 2)
    {
      throw Error(join(where, "children"), "an operation needs exactly two children");
    }
    node->Type = Node::Kind::Operation;
    node->Left = parseNode(j["children"][0], join(where, "children/0"), baseDirectory);
    node->Right = parseNode(j["children"][1], join(where, "children/1"), baseDirectory);
  }
  else if (j.contains("file"))
  {
    if (!j["file"].is_string() || j["file"].get<std::string>().empty())
    {
      throw Error(join(where, "file"), "must be a file name");
    }
    std::filesystem::path file = j["file"].get<std::string>();
    if (file.is_relative() && !baseDirectory.empty())
    {
      file = std::filesystem::path(baseDirectory) / file;
    }
    node->Type = Node::Kind::File;
    node->File = file.lexically_normal().string();
  }
  else if (j.contains("source"))
  {
    // A procedural source of the scene (ProceduralSources) with its numeric parameters.
    if (!j["source"].is_string())
    {
      throw Error(join(where, "source"), "must be a source name");
    }
    node->Type = Node::Kind::Source;
    node->SourceName = j["source"].get<std::string>();
    if (!ProceduralSources::find(node->SourceName))
    {
      throw Error(join(where, "source"), "unknown source '" + node->SourceName + "'");
    }
    if (j.contains("params"))
    {
      const json& params = j["params"];
      if (!params.is_object())
      {
        throw Error(join(where, "params"), "must be an object");
      }
      for (auto it = params.begin(); it != params.end(); ++it)
      {
        std::vector<double> values;
        const json& v = *it;
        if (v.is_number())
        {
          values.push_back(v.get<double>());
        }
        else if (v.is_array())
        {
          for (const json& e : v)
          {
            if (!e.is_number())
            {
              throw Error(join(join(where, "params"), it.key()), "must be numbers");
            }
            values.push_back(e.get<double>());
          }
        }
        else
        {
          throw Error(join(join(where, "params"), it.key()), "must be a number or numbers");
        }
        node->Params[it.key()] = values;
      }
    }
    const std::string problem = ProceduralSources::validate(node->SourceName, node->Params);
    if (!problem.empty())
    {
      throw Error(join(where, "params"), problem);
    }
  }
  else if (j.contains("implicit"))
  {
    // A functional shape (ImplicitShape's JSON) contoured into a closed mesh.
    node->Type = Node::Kind::Implicit;
    node->Resolution = 64;
    if (j.contains("resolution"))
    {
      if (!j["resolution"].is_number_integer() || j["resolution"].get<int>() < 8 ||
          j["resolution"].get<int>() > 1024)
      {
        throw Error(join(where, "resolution"), "must be an integer 8..1024");
      }
      node->Resolution = j["resolution"].get<int>();
    }
    try
    {
      node->Shape = std::make_shared<ImplicitShape>(
        ImplicitShape::parse(j["implicit"].dump(), join(where, "implicit")));
    }
    catch (const Error& e)
    {
      throw Error(join(where, "implicit"), e.reason());
    }
    const auto b = node->Shape->bounds();
    for (double v : b)
    {
      if (!std::isfinite(v))
      {
        throw Error(join(where, "implicit"), "the shape is unbounded (a half-space?)");
      }
    }
  }
  else
  {
    const std::string p = j["primitive"].is_string() ? j["primitive"].get<std::string>() : "";
    readVec3(j, "center", where, node->Center);
    if (p == "sphere")
    {
      node->Type = Node::Kind::Sphere;
      node->Radius = readPositive(j, "radius", where, 1.0);
      node->Resolution = readResolution(j, where, 32);
    }
    else if (p == "box")
    {
      node->Type = Node::Kind::Box;
      readVec3(j, "size", where, node->Size);
      for (double s : node->Size)
      {
        if (!(s > 0.0))
        {
          throw Error(join(where, "size"), "must be positive");
        }
      }
    }
    else if (p == "cylinder")
    {
      node->Type = Node::Kind::Cylinder;
      node->Radius = readPositive(j, "radius", where, 1.0);
      node->Height = readPositive(j, "height", where, 1.0);
      node->Resolution = readResolution(j, where, 32);
    }
    else
    {
      throw Error(join(where, "primitive"), "unknown primitive (sphere, box or cylinder)");
    }
  }
  if (j.contains("transform"))
  {
    const json& t = j["transform"];
    const std::string tw = join(where, "transform");
    if (!t.is_object())
    {
      throw Error(tw, "must be an object with translate, rotate, scale (or matrix)");
    }
    if (t.contains("matrix"))
    {
      const json& m = t["matrix"];
      if (!m.is_array() || m.size() != 16)
      {
        throw Error(join(tw, "matrix"), "must be 16 numbers (row by row)");
      }
      std::array<double, 16> a{};
      for (std::size_t k = 0; k < 16; ++k)
      {
        if (!m[k].is_number())
        {
          throw Error(join(tw, "matrix"), "must be 16 numbers (row by row)");
        }
        a[k] = m[k].get<double>();
      }
      if (a[15] == 0.0)
      {
        throw Error(join(tw, "matrix"), "the last element (w) must not be 0");
      }
      node->HasTransform = true;
      node->Matrix = Transform(a);
      return node;
    }
    double translate[3] = { 0, 0, 0 }, rotate[3] = { 0, 0, 0 }, scale[3] = { 1, 1, 1 };
    readVec3(t, "translate", tw, translate);
    readVec3(t, "rotate", tw, rotate);
    readVec3(t, "scale", tw, scale);
    if (scale[0] * scale[1] * scale[2] == 0.0)
    {
      throw Error(join(tw, "scale"), "must not be zero");
    }
    node->HasTransform = true;
    node->Matrix = Transform::fromTRS({ translate[0], translate[1], translate[2] },
      { rotate[0], rotate[1], rotate[2] },
      { scale[0], scale[1], scale[2] });
  }
  return node;
}

vtkSmartPointer<vtkPolyData> triangulated(vtkAlgorithm* source)
{
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(source->GetOutputPort());
  triangles->PassVertsOff();
  triangles->PassLinesOff();
  triangles->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(triangles->GetOutput());
  return out;
}

struct Evaluator
{
  const std::string& Subject;
  Reporter* Progress;
  const BooleanOptions& Options;

  std::string name(const CsgTree::Node& n) const
  {
    std::string s = this->Subject + ": at " + (n.Path.empty() ? "/" : n.Path);
    if (n.Type == CsgTree::Node::Kind::File)
    {
      s += " (" + std::filesystem::path(n.File).filename().string() + ")";
    }
    return s;
  }

  vtkSmartPointer<vtkPolyData> run(const CsgTree::Node& n) const
  {
    using Kind = CsgTree::Node::Kind;
    vtkSmartPointer<vtkPolyData> mesh;
    switch (n.Type)
    {
      case Kind::Operation:
      {
        auto a = this->run(*n.Left);
        auto b = this->run(*n.Right);
        if (this->Progress)
        {
          this->Progress->info(std::string("CSG ") + booleanOperationName(n.Operation) + " at " +
                               (n.Path.empty() ? "/" : n.Path));
        }
        mesh = booleanOperation(
          a, b, n.Operation, this->Options, this->name(*n.Left), this->name(*n.Right))
                 .Mesh;
        break;
      }
      case Kind::File:
      {
        vtkSmartPointer<vtkDataObject> data =
          ReaderRegistry::instance().read(n.File, this->Progress);
        auto* poly = vtkPolyData::SafeDownCast(data);
        if (!poly || poly->GetNumberOfPolys() == 0)
        {
          throw Error(
            this->name(n), "the file holds no surface polygons (CSG needs a closed mesh)");
        }
        mesh = poly;
        break;
      }
      case Kind::Sphere:
        mesh = makeCsgSphere(n.Center, n.Radius, n.Resolution);
        break;
      case Kind::Box:
        mesh = makeCsgBox(n.Center, n.Size);
        break;
      case Kind::Cylinder:
        mesh = makeCsgCylinder(n.Center, n.Radius, n.Height, n.Resolution);
        break;
      case Kind::Source:
      {
        vtkNew<vtkTriangleFilter> triangles;
        triangles->SetInputData(ProceduralSources::create(n.SourceName, n.Params));
        triangles->PassVertsOff();
        triangles->PassLinesOff();
        triangles->Update();
        mesh = vtkSmartPointer<vtkPolyData>::New();
        mesh->ShallowCopy(triangles->GetOutput());
        break;
      }
      case Kind::Implicit:
        mesh = contourImplicitShape(*n.Shape, n.Resolution);
        break;
    }
    if (n.HasTransform)
    {
      vtkNew<vtkMatrix4x4> m;
      n.Matrix.toVtk(m);
      vtkNew<vtkTransform> t;
      t->SetMatrix(m);
      vtkNew<vtkTransformPolyDataFilter> f;
      f->SetInputData(mesh);
      f->SetTransform(t);
      f->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
      f->Update();
      mesh = vtkSmartPointer<vtkPolyData>::New();
      mesh->ShallowCopy(f->GetOutput());
    }
    return mesh;
  }
};

int count(const CsgTree::Node* n, bool operations)
{
  if (!n)
  {
    return 0;
  }
  const bool isOp = n->Type == CsgTree::Node::Kind::Operation;
  return (isOp == operations ? 1 : 0) + count(n->Left.get(), operations) +
         count(n->Right.get(), operations);
}

void collectFiles(const CsgTree::Node* n, std::vector<std::string>& out)
{
  if (!n)
  {
    return;
  }
  if (n->Type == CsgTree::Node::Kind::File)
  {
    out.push_back(n->File);
  }
  collectFiles(n->Left.get(), out);
  collectFiles(n->Right.get(), out);
}
} // namespace

CsgTree CsgTree::fromJson(const std::string& jsonText,
  const std::string& subject,
  const std::string& baseDirectory)
{
  json root;
  try
  {
    root = json::parse(jsonText);
  }
  catch (const json::parse_error& e)
  {
    throw Error(subject, std::string("invalid JSON: ") + e.what());
  }
  CsgTree tree;
  tree.Subject = subject;
  std::string where = "/";
  const json* node = &root;
  if (root.is_object() && root.contains("format"))
  {
    if (root["format"] != "parallax-csg")
    {
      throw Error(subject, "at /format: expected \"parallax-csg\"");
    }
    if (root.value("version", 1) != 1)
    {
      throw Error(subject, "at /version: only version 1 is known");
    }
    if (!root.contains("root"))
    {
      throw Error(subject, "at /root: missing (the tree's top node)");
    }
    node = &root["root"];
    where = "/root";
  }
  try
  {
    tree.Root = parseNode(*node, where, baseDirectory);
  }
  catch (const Error& e)
  {
    throw Error(subject, "at " + std::string(e.what()));
  }
  return tree;
}

namespace
{
void rebaseNode(json& j, const std::filesystem::path& from, const std::filesystem::path& to)
{
  namespace fs = std::filesystem;
  if (j.is_array())
  {
    for (json& e : j)
    {
      rebaseNode(e, from, to);
    }
    return;
  }
  if (!j.is_object())
  {
    return;
  }
  if (j.contains("file") && j["file"].is_string())
  {
    const fs::path file = j["file"].get<std::string>();
    if (!file.empty() && file.is_relative())
    {
      const fs::path target = (from / file).lexically_normal();
      const fs::path rel = target.lexically_relative(to);
      j["file"] = (rel.empty() ? target : rel).generic_string();
    }
  }
  for (const char* key : { "root", "children" })
  {
    if (j.contains(key))
    {
      rebaseNode(j[key], from, to);
    }
  }
}
} // namespace

std::string CsgTree::rebaseFiles(const std::string& jsonText,
  const std::string& fromDirectory,
  const std::string& toDirectory)
{
  json root = json::parse(jsonText, nullptr, false);
  if (root.is_discarded())
  {
    return jsonText;
  }
  rebaseNode(root,
    std::filesystem::path(fromDirectory).lexically_normal(),
    std::filesystem::path(toDirectory).lexically_normal());
  return root.dump();
}

CsgTree CsgTree::load(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
  {
    throw Error(path, std::filesystem::exists(path) ? "cannot read the file" : "no such file");
  }
  std::stringstream text;
  text << in.rdbuf();
  const std::string dir = std::filesystem::absolute(path).parent_path().string();
  return fromJson(text.str(), path, dir);
}

vtkSmartPointer<vtkPolyData> CsgTree::evaluate(Reporter* reporter,
  const BooleanOptions& options) const
{
  if (!this->Root)
  {
    throw Error(this->Subject, "empty CSG tree");
  }
  Evaluator e{ this->Subject, reporter, options };
  return e.run(*this->Root);
}

int CsgTree::operationCount() const
{
  return count(this->Root.get(), true);
}

int CsgTree::leafCount() const
{
  return count(this->Root.get(), false);
}

std::vector<std::string> CsgTree::files() const
{
  std::vector<std::string> out;
  collectFiles(this->Root.get(), out);
  return out;
}

vtkSmartPointer<vtkPolyData> makeCsgSphere(const double center[3], double radius, int resolution)
{
  // Half a step off the x axis and an odd number of latitude bands: no vertex lies on the
  // planes x, y or z = centre, where boxes placed at the centre put their faces (a vertex
  // within rounding of the other surface is the hard case of floating-point CSG).
  const int theta = std::max(3, resolution);
  vtkNew<vtkSphereSource> s;
  s->SetCenter(0.0, 0.0, 0.0);
  s->SetRadius(radius);
  s->SetThetaResolution(theta);
  s->SetPhiResolution(std::max(3, (resolution / 2) | 1));
  s->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  s->LatLongTessellationOn(); // planar quads split the same way everywhere
  vtkNew<vtkTransform> t;
  t->Translate(center[0], center[1], center[2]);
  t->RotateZ(180.0 / theta);
  vtkNew<vtkTransformPolyDataFilter> f;
  f->SetInputConnection(s->GetOutputPort());
  f->SetTransform(t);
  f->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  return triangulated(f);
}

vtkSmartPointer<vtkPolyData> makeCsgBox(const double center[3], const double size[3])
{
  vtkNew<vtkCubeSource> c;
  c->SetCenter(center[0], center[1], center[2]);
  c->SetXLength(size[0]);
  c->SetYLength(size[1]);
  c->SetZLength(size[2]);
  c->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  return triangulated(c);
}

vtkSmartPointer<vtkPolyData> makeCsgCylinder(const double center[3],
  double radius,
  double height,
  int resolution)
{
  vtkNew<vtkCylinderSource> c;
  c->SetCenter(0, 0, 0);
  c->SetRadius(radius);
  c->SetHeight(height);
  c->SetResolution(std::max(3, resolution));
  c->CappingOn();
  c->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  // VTK's cylinder runs along y; turn it onto z (x, y, z) -> (x, -z, y)... then move.
  vtkNew<vtkTransform> t;
  t->Translate(center[0], center[1], center[2]);
  t->RotateX(90.0);
  vtkNew<vtkTransformPolyDataFilter> f;
  f->SetInputConnection(c->GetOutputPort());
  f->SetTransform(t);
  f->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  return triangulated(f);
}
} // namespace parallax
