// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxPluginManagerDialog_h
#define pxPluginManagerDialog_h

#include <QDialog>

#include <set>
#include <string>

class QLabel;
class QTableWidget;

namespace parallax
{
class PluginManager;

namespace gui
{
/**
 * Tools > Plugins: every plugin on the search path with its metadata, status and error, a
 * "load at start" switch per plugin, and a button to add a folder to the search path.
 */
class PluginManagerDialog : public QDialog
{
  Q_OBJECT

public:
  PluginManagerDialog(PluginManager& plugins, std::set<std::string> disabled, QWidget* parent);
  /** Fill the table from the manager (after a rescan). */
  void refresh();
  QTableWidget* table() const { return this->Table; }
  const std::set<std::string>& disabled() const { return this->Disabled; }

signals:
  /** The user switched loading at start on or off for a plugin. */
  void loadAtStartChanged(const QString& name, bool on);
  /** The user added a plugin folder. */
  void folderAdded(const QString& folder);

private:
  void showDetails();

  PluginManager& Plugins;
  std::set<std::string> Disabled;
  QTableWidget* Table = nullptr;
  QLabel* Details = nullptr;
  bool Filling = false;
};
} // namespace gui
} // namespace parallax

#endif
