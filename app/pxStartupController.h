// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxStartupController_h
#define pxStartupController_h

#include "pxCommandLineOptions.h"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

namespace parallax
{
namespace gui
{
class MainWindow;

/**
 * What parallax-gui does with its command line once the window exists: open the files, then
 * at the first frame that shows them print the --timing line and, for --screenshot, save the
 * PNG and quit (status 0; 2 if a file failed to load; 1 if the PNG could not be written; 3 if
 * no frame came within the time limit).
 */
class StartupController : public QObject
{
  Q_OBJECT

public:
  /** clock was started at the top of main(). */
  StartupController(MainWindow& window,
    const CommandLineOptions& options,
    const QElapsedTimer& clock,
    QObject* parent = nullptr);
  ~StartupController() override;

  /** Queue the startup files; call before entering the event loop. */
  void start();

  /** Seconds to wait for the first frame in --screenshot mode. */
  static constexpr int FrameTimeoutSeconds = 120;

private:
  void onLoadsFinished();
  void onFrame();
  void finishScreenshot();

  MainWindow& Window;
  CommandLineOptions Options;
  QElapsedTimer Clock;
  QTimer Watchdog;
  QMetaObject::Connection LoadsConnection;
  QMetaObject::Connection FrameConnection;
  bool WaitingForFrame = false;
  bool Done = false;
  qint64 FirstFrameMs = -1;
};
} // namespace gui
} // namespace parallax

#endif
