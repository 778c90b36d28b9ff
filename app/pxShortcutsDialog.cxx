// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxShortcutsDialog.h"

#include <QAction>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QMenu>
#include <QMenuBar>
#include <QTableWidget>
#include <QVBoxLayout>

#include <functional>
#include <vector>

namespace parallax
{
namespace gui
{
namespace
{
struct Row
{
  QString Where;
  QString What;
  QString Keys;
};

const std::vector<Row>& navigationRows()
{
  static const std::vector<Row> rows = {
    { "3D view", "Select the object under the cursor", "Left click" },
    { "Trackball", "Rotate", "Left drag" },
    { "Trackball", "Pan", "Middle drag, Shift+Left drag" },
    { "Trackball", "Zoom", "Wheel, Right drag" },
    { "Trackball", "Roll", "Ctrl+Left drag" },
    { "Trackball", "Fly to the point under the cursor", "F" },
    { "Fly", "Fly forward / backward", "Hold Left / Right button, A / Z" },
    { "Fly", "Steer", "Mouse while flying, Arrow keys" },
    { "Fly", "Sidestep instead of steering", "Ctrl + steering" },
    { "Fly", "Faster", "Shift + motion" },
    { "Fly", "Roll", "Ctrl+Shift + steering" },
    { "Fly", "Larger / smaller step", "+ / -" },
    { "Scene tree", "Rename", "F2, or click a selected name" },
    { "Scene tree", "Show / hide", "Check box" },
    { "Scene tree", "Move under another node", "Drag and drop" },
  };
  return rows;
}
} // namespace

ShortcutsDialog::ShortcutsDialog(const QMenuBar* menus, QWidget* parent)
  : QDialog(parent)
  , Table(new QTableWidget(this))
{
  this->setObjectName("ShortcutsDialog");
  this->setWindowTitle(tr("Keyboard Shortcuts"));
  std::vector<Row> rows;
  std::function<void(const QMenu*, const QString&)> visit =
    [&](const QMenu* menu, const QString& where)
  {
    for (const QAction* action : menu->actions())
    {
      const QString name = action->text().remove('&').remove(QStringLiteral("..."));
      if (action->menu())
      {
        visit(action->menu(), where + " > " + name);
        continue;
      }
      if (action->isSeparator() || action->shortcuts().isEmpty())
      {
        continue;
      }
      QStringList keys;
      for (const QKeySequence& k : action->shortcuts())
      {
        keys << k.toString(QKeySequence::NativeText);
      }
      rows.push_back({ where, name, keys.join(", ") });
    }
  };
  if (menus)
  {
    for (const QAction* top : menus->actions())
    {
      if (top->menu())
      {
        visit(top->menu(), top->text().remove('&'));
      }
    }
  }
  rows.insert(rows.end(), navigationRows().begin(), navigationRows().end());

  this->Table->setColumnCount(3);
  this->Table->setHorizontalHeaderLabels({ tr("Where"), tr("Action"), tr("Keys / mouse") });
  this->Table->setRowCount(static_cast<int>(rows.size()));
  for (int r = 0; r < static_cast<int>(rows.size()); ++r)
  {
    this->Table->setItem(r, 0, new QTableWidgetItem(rows[r].Where));
    this->Table->setItem(r, 1, new QTableWidgetItem(rows[r].What));
    this->Table->setItem(r, 2, new QTableWidgetItem(rows[r].Keys));
  }
  this->Table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  this->Table->setSelectionBehavior(QAbstractItemView::SelectRows);
  this->Table->verticalHeader()->hide();
  this->Table->horizontalHeader()->setStretchLastSection(true);
  this->Table->resizeColumnsToContents();

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(this->Table);
  layout->addWidget(buttons);
  this->resize(640, 560);
}

ShortcutsDialog::~ShortcutsDialog() = default;

QStringList ShortcutsDialog::rows() const
{
  QStringList out;
  for (int r = 0; r < this->Table->rowCount(); ++r)
  {
    out << this->Table->item(r, 0)->text() + "\t" + this->Table->item(r, 1)->text() + "\t" +
             this->Table->item(r, 2)->text();
  }
  return out;
}
} // namespace gui
} // namespace parallax
