// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxSceneTreeModel.h"

#include "pxError.h"
#include "pxSceneDocument.h"

#include <QApplication>
#include <QBrush>
#include <QFileInfo>
#include <QMimeData>
#include <QPalette>
#include <QStyle>
#include <QTimer>
#include <QUrl>

#include <algorithm>

namespace parallax
{
namespace gui
{
const char* const SceneTreeModel::NodeMimeType = "application/x-parallax-node-ids";

SceneTreeModel::SceneTreeModel(SceneDocument& document, QObject* parent)
  : QAbstractItemModel(parent)
  , Document(document)
{
  this->rebuildMirror();
  this->ListenerHandle =
    this->Document.addListener([this](const SceneChange& change) { this->onSceneChanged(change); });
}

SceneTreeModel::~SceneTreeModel()
{
  this->Document.removeListener(this->ListenerHandle);
}

void SceneTreeModel::rebuildMirror()
{
  this->Mirror.clear();
  const Scene& scene = this->Document.scene();
  this->Mirror[NoNode].Children = scene.roots();
  for (NodeId id : scene.depthFirst())
  {
    const Node& node = scene.at(id);
    Entry& entry = this->Mirror[id];
    entry.Parent = node.Parent;
    entry.Children = node.Children;
  }
}

void SceneTreeModel::onSceneChanged(const SceneChange& change)
{
  switch (change.What)
  {
    case SceneChange::Kind::Reset:
    case SceneChange::Kind::Structure:
      this->beginResetModel();
      this->rebuildMirror();
      this->endResetModel();
      break;
    case SceneChange::Kind::Node:
    {
      // The node and its subtree: names, check boxes, and the greyed look of hidden subtrees.
      std::vector<NodeId> stack{ change.Id };
      while (!stack.empty())
      {
        const NodeId id = stack.back();
        stack.pop_back();
        auto it = this->Mirror.find(id);
        if (id == NoNode || it == this->Mirror.end())
        {
          continue;
        }
        const QModelIndex first = this->indexOf(id, NameColumn);
        const QModelIndex last = this->indexOf(id, ObjectColumn);
        if (first.isValid())
        {
          emit this->dataChanged(first, last);
        }
        stack.insert(stack.end(), it->second.Children.begin(), it->second.Children.end());
      }
      break;
    }
    case SceneChange::Kind::Settings:
      break;
  }
}

int SceneTreeModel::rowOf(NodeId id) const
{
  auto it = this->Mirror.find(id);
  if (id == NoNode || it == this->Mirror.end())
  {
    return -1;
  }
  auto parent = this->Mirror.find(it->second.Parent);
  if (parent == this->Mirror.end())
  {
    return -1;
  }
  const auto& siblings = parent->second.Children;
  auto pos = std::find(siblings.begin(), siblings.end(), id);
  return pos == siblings.end() ? -1 : static_cast<int>(pos - siblings.begin());
}

QModelIndex SceneTreeModel::index(int row, int column, const QModelIndex& parent) const
{
  const NodeId parentId = this->nodeId(parent);
  if (parent.isValid() && parentId == NoNode)
  {
    return {};
  }
  auto it = this->Mirror.find(parentId);
  if (it == this->Mirror.end() || row < 0 || column < 0 || column >= ColumnCount ||
      row >= static_cast<int>(it->second.Children.size()))
  {
    return {};
  }
  return this->createIndex(row, column, static_cast<quintptr>(it->second.Children[row]));
}

QModelIndex SceneTreeModel::parent(const QModelIndex& child) const
{
  const NodeId id = this->nodeId(child);
  auto it = this->Mirror.find(id);
  if (id == NoNode || it == this->Mirror.end() || it->second.Parent == NoNode)
  {
    return {};
  }
  const int row = this->rowOf(it->second.Parent);
  return row < 0 ? QModelIndex()
                 : this->createIndex(row, 0, static_cast<quintptr>(it->second.Parent));
}

int SceneTreeModel::rowCount(const QModelIndex& parent) const
{
  if (parent.isValid() && parent.column() != 0)
  {
    return 0;
  }
  auto it = this->Mirror.find(this->nodeId(parent));
  return it == this->Mirror.end() ? 0 : static_cast<int>(it->second.Children.size());
}

int SceneTreeModel::columnCount(const QModelIndex&) const
{
  return ColumnCount;
}

NodeId SceneTreeModel::nodeId(const QModelIndex& index) const
{
  if (!index.isValid() || index.model() != this)
  {
    return NoNode;
  }
  return static_cast<NodeId>(index.internalId());
}

QModelIndex SceneTreeModel::indexOf(NodeId id, int column) const
{
  const int row = this->rowOf(id);
  if (row < 0 || column < 0 || column >= ColumnCount)
  {
    return {};
  }
  return this->createIndex(row, column, static_cast<quintptr>(id));
}

QVariant SceneTreeModel::data(const QModelIndex& index, int role) const
{
  const Node* node = this->Document.scene().find(this->nodeId(index));
  if (!node)
  {
    return {};
  }
  const ObjectSpec& object = node->Object;
  if (index.column() == NameColumn)
  {
    switch (role)
    {
      case Qt::DisplayRole:
      case Qt::EditRole:
        return QString::fromStdString(node->Name);
      case Qt::CheckStateRole:
        return node->Visible ? Qt::Checked : Qt::Unchecked;
      case Qt::DecorationRole:
      {
        QStyle* style = QApplication::style();
        switch (object.Type)
        {
          case ObjectSpec::Kind::None:
            return style->standardIcon(QStyle::SP_DirIcon);
          case ObjectSpec::Kind::File:
            return style->standardIcon(QStyle::SP_FileIcon);
          case ObjectSpec::Kind::Source:
            return style->standardIcon(QStyle::SP_ComputerIcon);
          case ObjectSpec::Kind::Filter:
            return style->standardIcon(QStyle::SP_FileDialogContentsView);
        }
        return {};
      }
      default:
        break;
    }
  }
  else if (index.column() == ObjectColumn && role == Qt::DisplayRole)
  {
    switch (object.Type)
    {
      case ObjectSpec::Kind::None:
        return tr("group");
      case ObjectSpec::Kind::File:
        return QFileInfo(QString::fromStdString(object.File)).fileName();
      case ObjectSpec::Kind::Source:
        return QString::fromStdString(object.Source);
      case ObjectSpec::Kind::Filter:
        return QString::fromStdString(object.Filter);
    }
  }
  if (role == Qt::ToolTipRole)
  {
    switch (object.Type)
    {
      case ObjectSpec::Kind::None:
        return tr("Group node (transform only)");
      case ObjectSpec::Kind::File:
        return tr("File: %1")
          .arg(QString::fromStdString(this->Document.scene().resolvePath(object.File)));
      case ObjectSpec::Kind::Source:
        return tr("Procedural source: %1").arg(QString::fromStdString(object.Source));
      case ObjectSpec::Kind::Filter:
        return tr("Filter: %1").arg(QString::fromStdString(object.describe()));
    }
  }
  if (role == Qt::ForegroundRole && !this->Document.scene().visibleInWorld(node->Id))
  {
    return QApplication::palette().brush(QPalette::Disabled, QPalette::Text);
  }
  return {};
}

bool SceneTreeModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
  const NodeId id = this->nodeId(index);
  const Node* node = this->Document.scene().find(id);
  if (!node || index.column() != NameColumn)
  {
    return false;
  }
  try
  {
    if (role == Qt::CheckStateRole)
    {
      const bool visible = static_cast<Qt::CheckState>(value.toInt()) == Qt::Checked;
      if (visible != node->Visible)
      {
        this->Document.setVisible(id, visible);
      }
      return true;
    }
    if (role == Qt::EditRole)
    {
      const std::string name = value.toString().trimmed().toStdString();
      if (name.empty())
      {
        return false;
      }
      if (name != node->Name)
      {
        this->Document.rename(id, name);
      }
      return true;
    }
  }
  catch (const std::exception& e)
  {
    emit this->editFailed(QString::fromStdString(e.what()));
  }
  return false;
}

Qt::ItemFlags SceneTreeModel::flags(const QModelIndex& index) const
{
  if (!index.isValid())
  {
    return Qt::ItemIsDropEnabled;
  }
  Qt::ItemFlags f =
    Qt::ItemIsSelectable | Qt::ItemIsEnabled | Qt::ItemIsDragEnabled | Qt::ItemIsDropEnabled;
  if (index.column() == NameColumn)
  {
    f |= Qt::ItemIsEditable | Qt::ItemIsUserCheckable;
  }
  return f;
}

QVariant SceneTreeModel::headerData(int section, Qt::Orientation orientation, int role) const
{
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
  {
    return {};
  }
  return section == NameColumn ? tr("Node") : tr("Shows");
}

Qt::DropActions SceneTreeModel::supportedDropActions() const
{
  return Qt::MoveAction | Qt::CopyAction | Qt::LinkAction;
}

Qt::DropActions SceneTreeModel::supportedDragActions() const
{
  return Qt::MoveAction;
}

QStringList SceneTreeModel::mimeTypes() const
{
  return { QString::fromLatin1(NodeMimeType), QStringLiteral("text/uri-list") };
}

QMimeData* SceneTreeModel::mimeData(const QModelIndexList& indexes) const
{
  QStringList ids;
  for (const QModelIndex& index : indexes)
  {
    const NodeId id = this->nodeId(index);
    if (id != NoNode && !ids.contains(QString::number(id)))
    {
      ids << QString::number(id);
    }
  }
  if (ids.isEmpty())
  {
    return nullptr;
  }
  auto* data = new QMimeData;
  data->setData(QString::fromLatin1(NodeMimeType), ids.join(',').toLatin1());
  return data;
}

QStringList SceneTreeModel::localFiles(const QMimeData* data)
{
  QStringList files;
  if (data && data->hasUrls())
  {
    for (const QUrl& url : data->urls())
    {
      if (url.isLocalFile())
      {
        files << url.toLocalFile();
      }
    }
  }
  return files;
}

std::vector<NodeId> SceneTreeModel::decodeNodes(const QMimeData* data)
{
  std::vector<NodeId> ids;
  if (!data || !data->hasFormat(QString::fromLatin1(NodeMimeType)))
  {
    return ids;
  }
  const QString text = QString::fromLatin1(data->data(QString::fromLatin1(NodeMimeType)));
  for (const QString& part : text.split(',', Qt::SkipEmptyParts))
  {
    bool ok = false;
    const int id = part.toInt(&ok);
    if (ok && id != NoNode)
    {
      ids.push_back(id);
    }
  }
  return ids;
}

bool SceneTreeModel::canDropMimeData(const QMimeData* data,
  Qt::DropAction,
  int,
  int,
  const QModelIndex& parent) const
{
  if (!localFiles(data).isEmpty())
  {
    return true;
  }
  const std::vector<NodeId> ids = decodeNodes(data);
  if (ids.empty())
  {
    return false;
  }
  const Scene& scene = this->Document.scene();
  const NodeId target = this->nodeId(parent);
  for (NodeId id : ids)
  {
    if (!scene.find(id) || (target != NoNode && scene.isAncestorOrSelf(id, target)))
    {
      return false;
    }
  }
  return true;
}

bool SceneTreeModel::dropMimeData(const QMimeData* data,
  Qt::DropAction action,
  int row,
  int column,
  const QModelIndex& parent)
{
  const QStringList files = localFiles(data);
  if (!files.isEmpty())
  {
    // Opening may ask questions; do it after the drop has finished.
    QTimer::singleShot(0, this, [this, files]() { emit this->filesDropped(files); });
    return true;
  }
  if (!this->canDropMimeData(data, action, row, column, parent))
  {
    return false;
  }
  const std::vector<NodeId> ids = decodeNodes(data);
  const NodeId target = this->nodeId(parent);
  // The view still works with its indexes while the drop is delivered: move afterwards.
  QTimer::singleShot(0,
    this,
    [this, ids, target, row]()
    {
      int at = row;
      for (NodeId id : ids)
      {
        QString why;
        if (!this->moveNode(id, target, at, &why))
        {
          emit this->editFailed(why);
          return;
        }
        if (at >= 0)
        {
          at = this->Document.scene().indexOf(id) + 1;
        }
      }
    });
  // The view must not remove the dragged rows itself (it would for a MoveAction it thinks it
  // has completed); removeRows is not implemented, so the default clear-or-remove is a no-op.
  return true;
}

bool SceneTreeModel::moveNode(NodeId id, NodeId newParent, int row, QString* why)
{
  const Scene& scene = this->Document.scene();
  const Node* node = scene.find(id);
  if (!node)
  {
    if (why)
    {
      *why = tr("The node to move no longer exists.");
    }
    return false;
  }
  int index = row;
  if (index >= 0 && node->Parent == newParent && scene.indexOf(id) < index)
  {
    --index; // the drop row counts the node itself, which is removed first
  }
  if (node->Parent == newParent &&
      (index < 0 ? scene.indexOf(id) == static_cast<int>(scene.children(newParent).size()) - 1
                 : scene.indexOf(id) == index))
  {
    return true; // dropped where it already is
  }
  try
  {
    this->Document.reparent(id, newParent, index);
  }
  catch (const std::exception& e)
  {
    if (why)
    {
      *why = QString::fromStdString(e.what());
    }
    return false;
  }
  return true;
}
} // namespace gui
} // namespace parallax
