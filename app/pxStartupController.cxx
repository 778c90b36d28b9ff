// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxStartupController.h"

#include "pxMainWindow.h"
#include "pxRenderView.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QImage>

#include <cstdio>

namespace parallax
{
namespace gui
{
StartupController::StartupController(MainWindow& window,
  const CommandLineOptions& options,
  const QElapsedTimer& clock,
  QObject* parent)
  : QObject(parent)
  , Window(window)
  , Options(options)
  , Clock(clock)
{
  this->Watchdog.setSingleShot(true);
  connect(&this->Watchdog,
    &QTimer::timeout,
    this,
    [this]()
    {
      if (this->Done)
      {
        return;
      }
      this->Done = true;
      std::fprintf(stderr,
        "parallax-gui: no frame was rendered within %d s; is the X server "
        "working (glxinfo)?\n",
        FrameTimeoutSeconds);
      QCoreApplication::exit(3);
    });
}

StartupController::~StartupController() = default;

void StartupController::start()
{
  this->LoadsConnection =
    connect(&this->Window, &MainWindow::loadsFinished, this, &StartupController::onLoadsFinished);
  this->Window.openStartupFiles(this->Options.Files);
  if (!this->Window.isBusy())
  {
    // Nothing to load (or the demo is missing): the first frame shows what there is.
    QTimer::singleShot(0, this, &StartupController::onLoadsFinished);
  }
  if (!this->Options.Screenshot.isEmpty())
  {
    this->Watchdog.start(FrameTimeoutSeconds * 1000);
  }
}

void StartupController::onLoadsFinished()
{
  if (this->WaitingForFrame || this->Done)
  {
    return;
  }
  disconnect(this->LoadsConnection);
  if (!this->Options.Timing && this->Options.Screenshot.isEmpty())
  {
    this->Done = true;
    return;
  }
  this->WaitingForFrame = true;
  // The time is taken when VTK finishes the frame; the rest runs outside VTK's Render().
  this->FrameConnection = connect(&this->Window,
    &MainWindow::frameRendered,
    this,
    [this]()
    {
      if (this->FirstFrameMs < 0)
      {
        this->FirstFrameMs = this->Clock.elapsed();
        QTimer::singleShot(0, this, &StartupController::onFrame);
      }
    });
  this->Window.view().render();
}

void StartupController::onFrame()
{
  disconnect(this->FrameConnection);
  if (this->Options.Timing)
  {
    std::printf("first-frame-ms: %lld\n", static_cast<long long>(this->FirstFrameMs));
    std::fflush(stdout);
  }
  if (!this->Options.Screenshot.isEmpty())
  {
    this->finishScreenshot();
    return;
  }
  this->Done = true;
}

void StartupController::finishScreenshot()
{
  if (this->Done)
  {
    return;
  }
  this->Done = true;
  this->Watchdog.stop();
  const QString path = this->Options.Screenshot;
  const QImage image = this->Window.view().grabFrame();
  if (image.isNull())
  {
    std::fprintf(stderr, "parallax-gui: could not read the rendered frame\n");
    QCoreApplication::exit(3);
    return;
  }
  QString why;
  if (!MainWindow::writePng(image, QFileInfo(path).absoluteFilePath(), &why))
  {
    std::fprintf(stderr, "parallax-gui: error: %s\n", why.toLocal8Bit().constData());
    QCoreApplication::exit(1);
    return;
  }
  const QStringList errors = this->Window.errors();
  if (!errors.isEmpty())
  {
    std::fprintf(stderr,
      "parallax-gui: %d file(s) failed to load (see above); the screenshot %s shows the rest\n",
      static_cast<int>(errors.size()),
      path.toLocal8Bit().constData());
    QCoreApplication::exit(2);
    return;
  }
  QCoreApplication::exit(0);
}
} // namespace gui
} // namespace parallax
