// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxSceneTreeView_h
#define pxSceneTreeView_h

#include "pxScene.h"

#include <QTreeView>

#include <set>

namespace parallax
{
namespace gui
{
class SceneTreeModel;

/**
 * The "Scene" dock's tree: single selection, drag-and-drop reparenting, dropping files.
 * Keeps the current node and the collapsed branches across model resets (every structural
 * edit resets the model), so an edit does not lose the user's place.
 */
class SceneTreeView : public QTreeView
{
  Q_OBJECT

public:
  explicit SceneTreeView(SceneTreeModel* model, QWidget* parent = nullptr);
  ~SceneTreeView() override;

  SceneTreeModel* sceneModel() const { return this->Model; }
  /** The selected node, or NoNode. */
  NodeId currentNode() const;
  /** Select (and show) a node; NoNode clears the selection. */
  void selectNode(NodeId id);
  /** Start editing the current node's name. */
  void renameCurrent();

signals:
  /** The selection changed (NoNode: nothing selected). */
  void currentNodeChanged(NodeId id);

private:
  void saveState();
  void restoreState();
  void onSelectionChanged();

  SceneTreeModel* Model;
  std::set<NodeId> Collapsed;
  NodeId SavedCurrent = NoNode;
  NodeId LastReported = NoNode;
};
} // namespace gui
} // namespace parallax

#endif
