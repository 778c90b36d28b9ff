// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxRecentFiles.h"

#include <QFileInfo>
#include <QSettings>

namespace parallax
{
namespace gui
{
namespace
{
const char* const Key = "recentFiles";

void store(const QStringList& files)
{
  QSettings settings("Parallax", "Parallax");
  settings.setValue(Key, files);
}
} // namespace

QStringList RecentFiles::list()
{
  QSettings settings("Parallax", "Parallax");
  QStringList files = settings.value(Key).toStringList();
  files.removeAll(QString());
  files.removeDuplicates();
  while (files.size() > MaxCount)
  {
    files.removeLast();
  }
  return files;
}

void RecentFiles::add(const QString& path)
{
  if (path.isEmpty())
  {
    return;
  }
  const QString absolute = QFileInfo(path).absoluteFilePath();
  QStringList files = list();
  files.removeAll(absolute);
  files.prepend(absolute);
  while (files.size() > MaxCount)
  {
    files.removeLast();
  }
  store(files);
}

void RecentFiles::remove(const QString& path)
{
  QStringList files = list();
  files.removeAll(QFileInfo(path).absoluteFilePath());
  store(files);
}

void RecentFiles::clear()
{
  store({});
}
} // namespace gui
} // namespace parallax
