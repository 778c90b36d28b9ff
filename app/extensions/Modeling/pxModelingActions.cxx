// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxModelingActions.h"

#include "pxCsgTree.h"
#include "pxDataWriter.h"
#include "pxError.h"
#include "pxGeometryCache.h"
#include "pxGuiReporter.h"
#include "pxImplicitShape.h"
#include "pxMainWindow.h"
#include "pxMeshBoolean.h"
#include "pxProceduralSources.h"
#include "pxSceneDocument.h"
#include "pxSplineSurface.h"

#include <QDateTime>
#include <QDir>
#include <QRegularExpression>
#include <QStandardPaths>

#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>

#include <nlohmann/json.hpp>

#include <cmath>

namespace parallax
{
namespace gui
{
namespace
{
vtkSmartPointer<vtkPolyData> worldSurface(MainWindow& window, NodeId id)
{
  const Scene& scene = window.document().scene();
  const Node& node = scene.at(id);
  if (node.Object.Type == ObjectSpec::Kind::None)
  {
    throw Error(node.Name, "this node has no geometry");
  }
  vtkSmartPointer<vtkPolyData> surface =
    window.cache().object(node.Object, scene, &window.reporter());
  vtkNew<vtkMatrix4x4> m;
  scene.worldTransform(id).toVtk(m);
  vtkNew<vtkTransform> t;
  t->SetMatrix(m);
  vtkNew<vtkTransformPolyDataFilter> f;
  f->SetInputData(surface);
  f->SetTransform(t);
  f->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  f->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(f->GetOutput());
  return out;
}

void fail(MainWindow& window, QString* error, const QString& text)
{
  window.reporter().error(text.toStdString());
  if (error)
  {
    *error = text;
  }
}
} // namespace

ModelingActions::ModelingActions(MainWindow& window)
  : Window(window)
{
}

QString ModelingActions::outputFolder()
{
  return QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) + "/modeling";
}

NodeId ModelingActions::addMesh(const QString& name, vtkPolyData* mesh, QString* error)
{
  if (!QDir().mkpath(outputFolder()))
  {
    fail(this->Window, error, outputFolder() + ": cannot create the folder");
    return NoNode;
  }
  QString base = name;
  base.replace(QRegularExpression("[^A-Za-z0-9_-]+"), "-");
  const QString path = outputFolder() + "/" + base + "-" +
                       QDateTime::currentDateTime().toString("yyyyMMdd-hhmmss-zzz") + ".vtp";
  DataWriter::write(mesh, path.toStdString());
  Node node;
  node.Name = name.toStdString();
  node.Object.Type = ObjectSpec::Kind::File;
  node.Object.File = path.toStdString();
  const NodeId id = this->Window.document().addNode(node);
  this->Window.requestRender();
  return id;
}

namespace
{
/**
 * A CSG leaf for a node's object in world coordinates ({"file"}, {"source", "params"} or the
 * node's own tree), or null JSON when the object cannot be written as a leaf (a filter).
 */
nlohmann::json csgLeaf(const Scene& scene, NodeId id)
{
  const Node& node = scene.at(id);
  nlohmann::json leaf;
  const ObjectSpec& o = node.Object;
  if (o.Type == ObjectSpec::Kind::File)
  {
    leaf["file"] = scene.resolvePath(o.File);
  }
  else if (o.Type == ObjectSpec::Kind::Source && !o.Description.empty())
  {
    nlohmann::json tree = nlohmann::json::parse(o.Description);
    leaf = tree.contains("root") ? tree["root"] : tree;
  }
  else if (o.Type == ObjectSpec::Kind::Source)
  {
    leaf["source"] = o.Source;
    nlohmann::json params = nlohmann::json::object();
    for (const auto& [k, v] : o.Params)
    {
      params[k] = v.size() == 1 ? nlohmann::json(v[0]) : nlohmann::json(v);
    }
    leaf["params"] = params;
  }
  else
  {
    return nullptr;
  }
  Transform world = scene.worldTransform(id);
  if (leaf.contains("transform"))
  {
    // A tree's own top transform: applied first, then the node's placement.
    const nlohmann::json& t = leaf["transform"];
    auto vec = [&](const char* key, const Vec3& fallback)
    {
      return t.contains(key)
               ? Vec3{ t[key][0].get<double>(), t[key][1].get<double>(), t[key][2].get<double>() }
               : fallback;
    };
    Transform own;
    if (t.contains("matrix"))
    {
      std::array<double, 16> m{};
      for (std::size_t k = 0; k < 16; ++k)
      {
        m[k] = t["matrix"][k].get<double>();
      }
      own = Transform(m);
    }
    else
    {
      own = Transform::fromTRS(
        vec("translate", { 0, 0, 0 }), vec("rotate", { 0, 0, 0 }), vec("scale", { 1, 1, 1 }));
    }
    world = world * own;
    leaf.erase("transform");
  }
  if (!world.isIdentity())
  {
    leaf["transform"] = { { "matrix", world.rowMajor() } };
  }
  return leaf;
}
} // namespace

NodeId ModelingActions::addObject(const QString& name, const ObjectSpec& object, QString* error)
{
  // Build it once here, so a problem is reported with its reason before the node exists.
  const Scene& scene = this->Window.document().scene();
  vtkSmartPointer<vtkPolyData> mesh = this->Window.cache().object(object, scene);
  if (!mesh || mesh->GetNumberOfPolys() == 0)
  {
    fail(this->Window, error, name + ": the result is empty");
    return NoNode;
  }
  Node node;
  node.Name = name.toStdString();
  node.Object = object;
  const NodeId id = this->Window.document().addNode(node);
  this->Window.requestRender();
  return id;
}

NodeId ModelingActions::booleanOfNodes(NodeId first,
  NodeId second,
  const QString& operation,
  QString* error)
{
  try
  {
    if (first == second)
    {
      throw Error("Boolean operation", "choose two different objects");
    }
    const BooleanOperation op = parseBooleanOperation(operation.toStdString());
    const Scene& scene = this->Window.document().scene();
    const std::string nameA = scene.at(first).Name;
    const std::string nameB = scene.at(second).Name;
    const QString name =
      QString::fromStdString(nameA + " " + booleanOperationName(op) + " " + nameB);
    const nlohmann::json a = csgLeaf(scene, first);
    const nlohmann::json b = csgLeaf(scene, second);
    NodeId id = NoNode;
    if (!a.is_null() && !b.is_null())
    {
      // A "csg" object: the tree is saved in the scene and evaluated on load.
      ObjectSpec csg;
      csg.Type = ObjectSpec::Kind::Source;
      csg.Source = "csg";
      csg.Description =
        nlohmann::json({ { "op", booleanOperationName(op) }, { "children", { a, b } } }).dump();
      // Evaluated here first so that errors name the two objects (the scene's evaluation
      // then finds the validated inputs in the boolean's cache).
      vtkSmartPointer<vtkPolyData> mesh =
        CsgTree::fromJson(csg.Description, name.toStdString(), scene.BaseDir).evaluate();
      if (!mesh || mesh->GetNumberOfPolys() == 0)
      {
        throw Error(name.toStdString(), "the result is empty (the objects do not overlap?)");
      }
      id = this->addObject(name, csg, error);
    }
    else
    {
      // A filter result cannot be a leaf: compute the mesh and save it as a file.
      auto ma = worldSurface(this->Window, first);
      auto mb = worldSurface(this->Window, second);
      const BooleanResult result = booleanOperation(ma, mb, op, BooleanOptions(), nameA, nameB);
      id = this->addMesh(name, result.Mesh.GetPointer(), error);
    }
    if (id == NoNode)
    {
      return NoNode;
    }
    this->Window.reporter().info(
      "CSG " + operation.toStdString() + " of " + nameA + " and " + nameB);
    this->Window.document().setVisible(first, false);
    this->Window.document().setVisible(second, false);
    return id;
  }
  catch (const Error& e)
  {
    fail(this->Window, error, QString::fromStdString(e.what()));
    return NoNode;
  }
}

NodeId ModelingActions::addTeapot(int resolution, QString* error)
{
  try
  {
    ObjectSpec teapot;
    teapot.Type = ObjectSpec::Kind::Source;
    teapot.Source = "teapot"; // saved as its parameters (registerModelingExtensions)
    teapot.Params["resolution"] = { static_cast<double>(resolution) };
    const std::string problem = ProceduralSources::validate("teapot", teapot.Params);
    if (!problem.empty())
    {
      throw Error("Utah teapot", problem);
    }
    return this->addObject(QStringLiteral("Utah teapot"), teapot, error);
  }
  catch (const Error& e)
  {
    fail(this->Window, error, QString::fromStdString(e.what()));
    return NoNode;
  }
}

NodeId ModelingActions::addImplicit(const QString& json, int resolution, QString* error)
{
  try
  {
    const ImplicitShape shape = ImplicitShape::parse(json.toStdString(), "implicit shape");
    const auto bounds = shape.bounds();
    for (double v : bounds)
    {
      if (!std::isfinite(v))
      {
        throw Error("implicit shape", "the shape is unbounded (a half-space?)");
      }
    }
    // A one-leaf "csg" object: the shape's description is saved in the scene.
    ObjectSpec implicit;
    implicit.Type = ObjectSpec::Kind::Source;
    implicit.Source = "csg";
    implicit.Description = nlohmann::json(
      { { "implicit", nlohmann::json::parse(json.toStdString()) },
        { "resolution",
          resolution } }).dump();
    CsgTree::fromJson(implicit.Description, "implicit shape", ""); // validate
    return this->addObject(QStringLiteral("Implicit shape"), implicit, error);
  }
  catch (const Error& e)
  {
    fail(this->Window, error, QString::fromStdString(e.what()));
    return NoNode;
  }
  catch (const nlohmann::json::exception& e)
  {
    fail(this->Window, error, QStringLiteral("implicit shape: ") + e.what());
    return NoNode;
  }
}
} // namespace gui
} // namespace parallax
