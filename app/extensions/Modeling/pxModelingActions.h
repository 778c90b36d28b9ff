// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxModelingActions_h
#define pxModelingActions_h

#include "pxScene.h"

#include <QString>

class vtkPolyData;

namespace parallax
{
namespace gui
{
class MainWindow;

/**
 * The desktop app's modeling operations, without dialogs (the menus call these; tests too).
 * Results are scene objects added through the SceneDocument (undoable, saved with the
 * scene as their description, not as a file): a boolean is a "csg" object whose leaves are
 * the two nodes' files or sources in world coordinates, the teapot a "teapot" source, an
 * implicit shape a one-leaf "csg" object. Only a boolean of filter results is computed and
 * saved as XML PolyData under the app's data folder (modeling/). Each returns the new node,
 * or NoNode with the reason in error (also logged).
 */
class ModelingActions
{
public:
  explicit ModelingActions(MainWindow& window);

  /** first OP second of two nodes' surfaces in world coordinates; hides the two inputs. */
  NodeId booleanOfNodes(NodeId first, NodeId second, const QString& operation, QString* error);
  /** The Utah teapot's Bezier patches tessellated at resolution quads per patch side. */
  NodeId addTeapot(int resolution, QString* error);
  /** An implicit shape (JSON, docs/user/modeling.md) contoured at resolution cells. */
  NodeId addImplicit(const QString& json, int resolution, QString* error);

  /** The folder the generated meshes go to. */
  static QString outputFolder();

private:
  NodeId addMesh(const QString& name, vtkPolyData* mesh, QString* error);
  NodeId addObject(const QString& name, const ObjectSpec& object, QString* error);
  MainWindow& Window;
};
} // namespace gui
} // namespace parallax

#endif
