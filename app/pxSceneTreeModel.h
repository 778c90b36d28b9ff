// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxSceneTreeModel_h
#define pxSceneTreeModel_h

#include "pxScene.h"

#include <QAbstractItemModel>
#include <QStringList>

#include <map>
#include <vector>

namespace parallax
{
class SceneDocument;
struct SceneChange;

namespace gui
{
/**
 * The scene graph of a SceneDocument as a Qt item model: one row per node, column 0 the name
 * (editable, with a visibility check box), column 1 what the node shows. Every edit made
 * through the model (rename, visibility, drag-and-drop reparenting) goes through the
 * document, so it is undoable; the model follows the document through its listener.
 *
 * The structure is mirrored (rebuilt between beginResetModel and endResetModel), so views
 * never see a half-changed tree. An index's internalId is its NodeId.
 */
class SceneTreeModel : public QAbstractItemModel
{
  Q_OBJECT

public:
  /** The local file paths of a drag's URLs (shared with the main window's drop target). */
  static QStringList localFiles(const QMimeData* data);

  enum Column
  {
    NameColumn = 0,
    ObjectColumn = 1,
    ColumnCount = 2
  };
  /** MIME type of dragged nodes: the node ids as comma-separated decimal text. */
  static const char* const NodeMimeType;

  explicit SceneTreeModel(SceneDocument& document, QObject* parent = nullptr);
  ~SceneTreeModel() override;

  QModelIndex index(int row, int column, const QModelIndex& parent = QModelIndex()) const override;
  QModelIndex parent(const QModelIndex& child) const override;
  int rowCount(const QModelIndex& parent = QModelIndex()) const override;
  int columnCount(const QModelIndex& parent = QModelIndex()) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;
  QVariant headerData(int section,
    Qt::Orientation orientation,
    int role = Qt::DisplayRole) const override;

  Qt::DropActions supportedDropActions() const override;
  Qt::DropActions supportedDragActions() const override;
  QStringList mimeTypes() const override;
  QMimeData* mimeData(const QModelIndexList& indexes) const override;
  bool canDropMimeData(const QMimeData* data,
    Qt::DropAction action,
    int row,
    int column,
    const QModelIndex& parent) const override;
  bool dropMimeData(const QMimeData* data,
    Qt::DropAction action,
    int row,
    int column,
    const QModelIndex& parent) override;

  /** NoNode for an invalid index. */
  NodeId nodeId(const QModelIndex& index) const;
  /** The index of a node (invalid if the node is not in the scene). */
  QModelIndex indexOf(NodeId id, int column = NameColumn) const;

  /**
   * Move node under newParent before position row (-1: last), as a drop does. row counts the
   * current children of newParent (the node itself included when it is already there).
   * Returns false, with a reason in why, for a cycle or an unknown node.
   */
  bool moveNode(NodeId id, NodeId newParent, int row, QString* why = nullptr);

signals:
  /** Local files were dropped on the tree: open them. */
  void filesDropped(const QStringList& paths);
  /** An edit was refused (e.g. moving a node under its own child). */
  void editFailed(const QString& message);

private:
  struct Entry
  {
    NodeId Parent = NoNode;
    std::vector<NodeId> Children;
  };

  void onSceneChanged(const SceneChange& change);
  void rebuildMirror();
  int rowOf(NodeId id) const;
  static std::vector<NodeId> decodeNodes(const QMimeData* data);

  SceneDocument& Document;
  int ListenerHandle = 0;
  std::map<NodeId, Entry> Mirror; // Mirror[NoNode] lists the top-level nodes
};
} // namespace gui
} // namespace parallax

#endif
