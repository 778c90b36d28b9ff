// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxUserPrompts.h"

#include <QMessageBox>
#include <QMutex>
#include <QMutexLocker>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace parallax
{
namespace gui
{
namespace
{
bool forcedNonInteractive = false;

QMutex& recordMutex()
{
  static QMutex mutex;
  return mutex;
}

QStringList& records()
{
  static QStringList list;
  return list;
}
} // namespace

bool UserPrompts::isNonInteractive()
{
  if (forcedNonInteractive)
  {
    return true;
  }
  const char* env = std::getenv("PARALLAX_GUI_NONINTERACTIVE");
  return env && *env && std::strcmp(env, "0") != 0;
}

void UserPrompts::setNonInteractive(bool on)
{
  forcedNonInteractive = on;
}

void UserPrompts::showError(QWidget* parent,
  const QString& title,
  const QString& text,
  const QString& details)
{
  {
    QMutexLocker lock(&recordMutex());
    records().append(text);
  }
  if (isNonInteractive())
  {
    std::fprintf(stderr, "parallax-gui: error: %s\n", text.toLocal8Bit().constData());
    if (!details.isEmpty())
    {
      std::fprintf(stderr, "%s\n", details.toLocal8Bit().constData());
    }
    std::fflush(stderr);
    return;
  }
  QMessageBox box(QMessageBox::Critical, title, text, QMessageBox::Ok, parent);
  if (!details.isEmpty())
  {
    box.setDetailedText(details);
  }
  box.exec();
}

UserPrompts::SaveChoice UserPrompts::askToSave(QWidget* parent, const QString& documentName)
{
  if (isNonInteractive())
  {
    return SaveChoice::Discard;
  }
  QMessageBox box(QMessageBox::Warning,
    QObject::tr("Unsaved changes"),
    QObject::tr("The scene \"%1\" has unsaved changes.").arg(documentName),
    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel,
    parent);
  box.setInformativeText(QObject::tr("Do you want to save them?"));
  box.setDefaultButton(QMessageBox::Save);
  switch (box.exec())
  {
    case QMessageBox::Save:
      return SaveChoice::Save;
    case QMessageBox::Discard:
      return SaveChoice::Discard;
    default:
      return SaveChoice::Cancel;
  }
}

QStringList UserPrompts::recordedErrors()
{
  QMutexLocker lock(&recordMutex());
  return records();
}

void UserPrompts::clearRecordedErrors()
{
  QMutexLocker lock(&recordMutex());
  records().clear();
}
} // namespace gui
} // namespace parallax
