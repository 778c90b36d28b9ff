// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxModelingActions.h"

#include "pxError.h"
#include "pxGeometryCache.h"
#include "pxGuiReporter.h"
#include "pxImplicitShape.h"
#include "pxMainWindow.h"
#include "pxMeshBoolean.h"
#include "pxPolyDataWriter.h"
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
  writePolyData(path.toStdString(), mesh);
  Node node;
  node.Name = name.toStdString();
  node.Object.Type = ObjectSpec::Kind::File;
  node.Object.File = path.toStdString();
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
    auto a = worldSurface(this->Window, first);
    auto b = worldSurface(this->Window, second);
    const BooleanResult result = booleanOperation(a, b, op, BooleanOptions(), nameA, nameB);
    this->Window.reporter().info("CSG " + operation.toStdString() + ": " +
                                 std::to_string(result.Triangles) + " triangles, volume " +
                                 std::to_string(result.Volume));
    const NodeId id =
      this->addMesh(QString::fromStdString(nameA + " " + booleanOperationName(op) + " " + nameB),
        result.Mesh.GetPointer(),
        error);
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
    auto mesh = tessellatePatches(utahTeapotPatches(), resolution);
    return this->addMesh(QStringLiteral("Utah teapot"), mesh.GetPointer(), error);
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
    auto mesh = contourImplicitShape(shape, resolution);
    if (mesh->GetNumberOfPolys() == 0)
    {
      throw Error("implicit shape", "the surface is empty (no point with f < 0 in the grid)");
    }
    return this->addMesh(QStringLiteral("Implicit shape"), mesh.GetPointer(), error);
  }
  catch (const Error& e)
  {
    fail(this->Window, error, QString::fromStdString(e.what()));
    return NoNode;
  }
}
} // namespace gui
} // namespace parallax
