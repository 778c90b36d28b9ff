// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxShortcutsDialog_h
#define pxShortcutsDialog_h

#include <QDialog>

class QMenuBar;
class QTableWidget;

namespace parallax
{
namespace gui
{
/**
 * Help > Keyboard Shortcuts: every menu action that has a shortcut (read from the menu bar,
 * so the list cannot drift from the menus) followed by the mouse and keys of the two
 * navigation modes.
 */
class ShortcutsDialog : public QDialog
{
  Q_OBJECT

public:
  ShortcutsDialog(const QMenuBar* menus, QWidget* parent = nullptr);
  ~ShortcutsDialog() override;

  /** The rows shown: "Where\tWhat\tKeys" (tests). */
  QStringList rows() const;

private:
  QTableWidget* Table;
};
} // namespace gui
} // namespace parallax

#endif
