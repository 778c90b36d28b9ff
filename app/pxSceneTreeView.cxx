// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxSceneTreeView.h"

#include "pxSceneTreeModel.h"

#include <QHeaderView>
#include <QItemSelectionModel>

#include <functional>

namespace parallax
{
namespace gui
{
SceneTreeView::SceneTreeView(SceneTreeModel* model, QWidget* parent)
  : QTreeView(parent)
  , Model(model)
{
  this->setObjectName("SceneTree");
  this->setModel(model);
  this->setSelectionMode(QAbstractItemView::SingleSelection);
  this->setSelectionBehavior(QAbstractItemView::SelectRows);
  this->setDragEnabled(true);
  this->setAcceptDrops(true);
  this->setDropIndicatorShown(true);
  this->setDragDropMode(QAbstractItemView::DragDrop);
  this->setDefaultDropAction(Qt::MoveAction);
  this->setEditTriggers(QAbstractItemView::EditKeyPressed | QAbstractItemView::SelectedClicked);
  this->setUniformRowHeights(true);
  this->setAlternatingRowColors(true);
  this->header()->setStretchLastSection(true);
  this->header()->setSectionResizeMode(SceneTreeModel::NameColumn, QHeaderView::Stretch);
  this->header()->setSectionResizeMode(SceneTreeModel::ObjectColumn, QHeaderView::ResizeToContents);
  this->header()->setStretchLastSection(false);

  connect(model, &QAbstractItemModel::modelAboutToBeReset, this, &SceneTreeView::saveState);
  connect(model, &QAbstractItemModel::modelReset, this, &SceneTreeView::restoreState);
  connect(this->selectionModel(),
    &QItemSelectionModel::currentRowChanged,
    this,
    &SceneTreeView::onSelectionChanged);
  connect(this->selectionModel(),
    &QItemSelectionModel::selectionChanged,
    this,
    &SceneTreeView::onSelectionChanged);
  this->expandAll();
}

SceneTreeView::~SceneTreeView() = default;

NodeId SceneTreeView::currentNode() const
{
  const QModelIndexList rows = this->selectionModel()->selectedRows(SceneTreeModel::NameColumn);
  return rows.isEmpty() ? NoNode : this->Model->nodeId(rows.first());
}

void SceneTreeView::selectNode(NodeId id)
{
  const QModelIndex index = this->Model->indexOf(id);
  if (!index.isValid())
  {
    this->selectionModel()->clearSelection();
    this->selectionModel()->setCurrentIndex(QModelIndex(), QItemSelectionModel::Clear);
    this->onSelectionChanged();
    return;
  }
  for (QModelIndex p = index.parent(); p.isValid(); p = p.parent())
  {
    this->expand(p);
  }
  this->selectionModel()->setCurrentIndex(
    index, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
  this->scrollTo(index);
  this->onSelectionChanged();
}

void SceneTreeView::renameCurrent()
{
  const QModelIndex index = this->Model->indexOf(this->currentNode());
  if (index.isValid())
  {
    this->setCurrentIndex(index);
    this->edit(index);
  }
}

void SceneTreeView::saveState()
{
  this->SavedCurrent = this->currentNode();
  this->Collapsed.clear();
  std::function<void(const QModelIndex&)> visit = [&](const QModelIndex& parent)
  {
    const int rows = this->Model->rowCount(parent);
    for (int r = 0; r < rows; ++r)
    {
      const QModelIndex child = this->Model->index(r, 0, parent);
      if (this->Model->rowCount(child) > 0 && !this->isExpanded(child))
      {
        this->Collapsed.insert(this->Model->nodeId(child));
      }
      visit(child);
    }
  };
  visit(QModelIndex());
}

void SceneTreeView::restoreState()
{
  // New branches open; the ones the user closed stay closed.
  this->expandAll();
  for (NodeId id : this->Collapsed)
  {
    const QModelIndex index = this->Model->indexOf(id);
    if (index.isValid())
    {
      this->collapse(index);
    }
  }
  const QModelIndex current = this->Model->indexOf(this->SavedCurrent);
  if (current.isValid())
  {
    this->selectionModel()->setCurrentIndex(
      current, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
  }
  this->onSelectionChanged();
}

void SceneTreeView::onSelectionChanged()
{
  const NodeId id = this->currentNode();
  if (id != this->LastReported)
  {
    this->LastReported = id;
    emit this->currentNodeChanged(id);
  }
}
} // namespace gui
} // namespace parallax
