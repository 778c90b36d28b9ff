// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxPluginManagerDialog.h"

#include "pxPluginManager.h"

#include <QColor>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace parallax
{
namespace gui
{
namespace
{
enum Column
{
  NameColumn,
  VersionColumn,
  StatusColumn,
  LoadColumn,
  ProvidesColumn,
  PathColumn,
  ColumnCount
};

QString joined(const std::vector<std::string>& items)
{
  QStringList list;
  for (const auto& i : items)
  {
    list << QString::fromStdString(i);
  }
  return list.join(QStringLiteral(", "));
}
} // namespace

PluginManagerDialog::PluginManagerDialog(PluginManager& plugins,
  std::set<std::string> disabled,
  QWidget* parent)
  : QDialog(parent)
  , Plugins(plugins)
  , Disabled(std::move(disabled))
  , Table(new QTableWidget(this))
  , Details(new QLabel(this))
{
  this->setObjectName(QStringLiteral("pluginManagerDialog"));
  this->setWindowTitle(tr("Plugins"));
  this->resize(900, 420);
  this->Table->setObjectName(QStringLiteral("pluginTable"));
  this->Table->setColumnCount(ColumnCount);
  this->Table->setHorizontalHeaderLabels(
    { tr("Name"), tr("Version"), tr("Status"), tr("Load at start"), tr("Provides"), tr("Path") });
  this->Table->horizontalHeader()->setStretchLastSection(true);
  this->Table->setSelectionBehavior(QAbstractItemView::SelectRows);
  this->Table->setSelectionMode(QAbstractItemView::SingleSelection);
  this->Table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  this->Details->setObjectName(QStringLiteral("pluginDetails"));
  this->Details->setWordWrap(true);
  this->Details->setTextInteractionFlags(Qt::TextSelectableByMouse);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  QPushButton* add = buttons->addButton(tr("Add Folder..."), QDialogButtonBox::ActionRole);
  add->setObjectName(QStringLiteral("pluginAddFolder"));
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(add,
    &QPushButton::clicked,
    this,
    [this]()
    {
      const QString folder = QFileDialog::getExistingDirectory(this, tr("Plugin Folder"));
      if (!folder.isEmpty())
      {
        emit this->folderAdded(folder);
        this->refresh();
      }
    });
  connect(
    this->Table, &QTableWidget::itemSelectionChanged, this, &PluginManagerDialog::showDetails);
  connect(this->Table,
    &QTableWidget::itemChanged,
    this,
    [this](QTableWidgetItem* item)
    {
      if (this->Filling || item->column() != LoadColumn)
      {
        return;
      }
      const std::string name = this->Table->item(item->row(), NameColumn)->text().toStdString();
      const bool on = item->checkState() == Qt::Checked;
      if (on)
      {
        this->Disabled.erase(name);
      }
      else
      {
        this->Disabled.insert(name);
      }
      emit this->loadAtStartChanged(QString::fromStdString(name), on);
    });

  auto* layout = new QVBoxLayout(this);
  auto* paths = new QLabel(this);
  QStringList folders;
  for (const auto& p : plugins.searchPaths())
  {
    folders << QString::fromStdString(p);
  }
  paths->setText(tr("Search path: %1").arg(folders.join(QStringLiteral(" : "))));
  paths->setWordWrap(true);
  layout->addWidget(paths);
  layout->addWidget(this->Table, 1);
  layout->addWidget(this->Details);
  layout->addWidget(buttons);
  this->refresh();
}

void PluginManagerDialog::refresh()
{
  this->Filling = true;
  const auto& records = this->Plugins.plugins();
  this->Table->setRowCount(static_cast<int>(records.size()));
  for (int row = 0; row < static_cast<int>(records.size()); ++row)
  {
    const PluginRecord& r = records[static_cast<std::size_t>(row)];
    auto set = [&](int column, const QString& text)
    {
      auto* item = new QTableWidgetItem(text);
      item->setToolTip(QString::fromStdString(r.Error.empty() ? r.Description : r.Error));
      this->Table->setItem(row, column, item);
      return item;
    };
    set(NameColumn, QString::fromStdString(r.Name));
    set(VersionColumn, QString::fromStdString(r.Version));
    QTableWidgetItem* status = set(StatusColumn, QString::fromLatin1(pluginStateName(r.Status)));
    if (r.Status == PluginRecord::State::Failed)
    {
      status->setForeground(Qt::red);
    }
    auto* load = set(LoadColumn, QString());
    load->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsUserCheckable);
    load->setCheckState(this->Disabled.count(r.Name) ? Qt::Unchecked : Qt::Checked);
    QStringList provides;
    if (!r.Readers.empty())
    {
      provides << tr("readers: %1").arg(joined(r.Readers));
    }
    if (!r.MimeTypes.empty())
    {
      provides << tr("MIME types: %1").arg(joined(r.MimeTypes));
    }
    if (!r.Filters.empty())
    {
      provides << tr("filters: %1").arg(joined(r.Filters));
    }
    if (!r.Panels.empty())
    {
      provides << tr("panels: %1").arg(joined(r.Panels));
    }
    if (!r.RenderPasses.empty())
    {
      provides << tr("render passes: %1").arg(joined(r.RenderPasses));
    }
    if (!r.TrackerDrivers.empty())
    {
      provides << tr("tracker drivers: %1").arg(joined(r.TrackerDrivers));
    }
    if (!r.SoundSources.empty())
    {
      provides << tr("sound sources: %1").arg(joined(r.SoundSources));
    }
    if (!r.Warnings.empty())
    {
      status->setForeground(QColor(200, 120, 0));
      status->setToolTip(tr("%n warning(s), see the details", "", int(r.Warnings.size())));
    }
    set(ProvidesColumn, provides.join(QStringLiteral("; ")));
    set(PathColumn, QString::fromStdString(r.Path));
  }
  this->Table->resizeColumnsToContents();
  this->Filling = false;
  this->showDetails();
}

void PluginManagerDialog::showDetails()
{
  const auto& records = this->Plugins.plugins();
  const int row = this->Table->currentRow();
  if (row < 0 || row >= static_cast<int>(records.size()))
  {
    this->Details->setText(records.empty() ? tr("No plugins found on the search path.")
                                           : tr("Select a plugin to see its details."));
    return;
  }
  const PluginRecord& r = records[static_cast<std::size_t>(row)];
  QString text = tr("<b>%1</b> %2 (plugin API %3)<br>%4<br>%5")
                   .arg(QString::fromStdString(r.Name).toHtmlEscaped(),
                     QString::fromStdString(r.Version).toHtmlEscaped())
                   .arg(r.ApiVersion)
                   .arg(QString::fromStdString(r.Description).toHtmlEscaped(),
                     QString::fromStdString(r.Path).toHtmlEscaped());
  if (!r.Error.empty())
  {
    text += tr("<br><span style='color:red'>Error: %1</span>")
              .arg(QString::fromStdString(r.Error).toHtmlEscaped());
  }
  for (const std::string& w : r.Warnings)
  {
    text += tr("<br><span style='color:#c07800'>Warning: %1</span>")
              .arg(QString::fromStdString(w).toHtmlEscaped());
  }
  this->Details->setText(text);
}
} // namespace gui
} // namespace parallax
