// SPDX-License-Identifier: GPL-3.0-or-later
// parallax-gui: the Parallax desktop workbench. See docs/user/gui.md.

#include "pxCommandLineOptions.h"
#include "pxDisplayCheck.h"
#include "pxMainWindow.h"
#include "pxResources.h"
#include "pxStartupController.h"
#include "pxUserPrompts.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QSurfaceFormat>
#include <QVTKOpenGLNativeWidget.h>

#include <cstdio>
#include <string>

int main(int argc, char* argv[])
{
  QElapsedTimer clock; // --timing measures from here
  clock.start();
  using parallax::gui::CommandLineOptions;

  const CommandLineOptions options =
    CommandLineOptions::parse(CommandLineOptions::fromArgv(argc, argv));
  if (!options.Error.isEmpty())
  {
    std::fprintf(stderr,
      "parallax-gui: %s\nTry 'parallax-gui --help'.\n",
      options.Error.toLocal8Bit().constData());
    return 2;
  }
  if (options.Help)
  {
    std::fputs(CommandLineOptions::helpText().toLocal8Bit().constData(), stdout);
    return 0;
  }
  if (options.Version)
  {
    std::puts(CommandLineOptions::versionText().toLocal8Bit().constData());
    return 0;
  }

  // Qt's xcb platform aborts without an X server: check first, and say what to do instead.
  std::string why;
  if (!parallax::gui::DisplayCheck::available(why))
  {
    std::fprintf(stderr, "%s\n", why.c_str());
    return 2;
  }
  const std::string note = parallax::gui::DisplayCheck::forceXcbPlatform();
  if (!note.empty())
  {
    std::fprintf(stderr, "%s\n", note.c_str());
  }

  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication::setOrganizationName("Parallax");
  QApplication::setApplicationName("Parallax");
  QApplication::setApplicationVersion(QString::fromLatin1(parallax::version()));
  QApplication app(argc, argv);
  parallax::gui::DisplayCheck::release(); // Qt has its own connection now

  parallax::gui::MainWindow::Options windowOptions;
  windowOptions.PluginPaths = options.PluginPaths;
  if (!options.Screenshot.isEmpty())
  {
    // A batch run: no dialogs, and the user's settings are neither used nor changed.
    parallax::gui::UserPrompts::setNonInteractive(true);
    windowOptions.UseSettings = false;
  }
  parallax::gui::MainWindow window(windowOptions);
  if (options.Size.isValid())
  {
    window.resize(options.Size);
  }
  parallax::gui::StartupController startup(window, options, clock);
  window.show();
  startup.start();
  return app.exec();
}
