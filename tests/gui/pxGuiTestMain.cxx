// SPDX-License-Identifier: GPL-3.0-or-later
// The GUI test driver: one QApplication for all tests, on the X server named by DISPLAY,
// with a private settings folder and no modal dialogs.

#include "pxDisplayCheck.h"

#include <QApplication>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QVTKOpenGLNativeWidget.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);

  // No display is a failure, not a skip: CI always provides Xvfb.
  std::string why;
  if (!parallax::gui::DisplayCheck::available(why))
  {
    std::fprintf(stderr,
      "GUI tests FAILED: they need an X server.\n  %s\n"
      "  Start one and point DISPLAY at it, e.g.\n"
      "    Xvfb :55 -screen 0 1280x1024x24 &  DISPLAY=:55 ctest -L gui\n",
      why.c_str());
    return 1;
  }
  parallax::gui::DisplayCheck::forceXcbPlatform();

  // Never block on a dialog, never touch the user's settings.
  setenv("PARALLAX_GUI_NONINTERACTIVE", "1", 1);
  QTemporaryDir config(QDir::tempPath() + "/parallax-gui-test-config-XXXXXX");
  if (!config.isValid())
  {
    std::fprintf(stderr, "GUI tests FAILED: cannot create a temporary settings folder\n");
    return 1;
  }
  setenv("XDG_CONFIG_HOME", config.path().toLocal8Bit().constData(), 1);
  if (!std::getenv("XDG_RUNTIME_DIR"))
  {
    setenv("XDG_RUNTIME_DIR", config.path().toLocal8Bit().constData(), 1);
  }

  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication::setOrganizationName("Parallax");
  QApplication::setApplicationName("Parallax");
  QApplication app(argc, argv);
  parallax::gui::DisplayCheck::release();
  QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, config.path());
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, config.path());
  return RUN_ALL_TESTS();
}
