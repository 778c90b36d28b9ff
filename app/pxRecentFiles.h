// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxRecentFiles_h
#define pxRecentFiles_h

#include <QStringList>

namespace parallax
{
namespace gui
{
/**
 * File > Open Recent: the last opened or saved files, newest first, at most MaxCount, kept in
 * QSettings (organisation "Parallax", application "Parallax", key "recentFiles").
 */
class RecentFiles
{
public:
  static constexpr int MaxCount = 10;

  static QStringList list();
  /** Put path (made absolute) first, dropping an older copy and the oldest beyond MaxCount. */
  static void add(const QString& path);
  static void remove(const QString& path);
  static void clear();

  RecentFiles() = delete;
};
} // namespace gui
} // namespace parallax

#endif
