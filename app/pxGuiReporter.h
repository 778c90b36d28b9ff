// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxGuiReporter_h
#define pxGuiReporter_h

#include "pxReporter.h"

#include <QObject>
#include <QString>
#include <QStringList>

#include <atomic>
#include <chrono>
#include <mutex>

namespace parallax
{
namespace gui
{
/**
 * The GUI's parallax::Reporter. It may be called from any thread (loader workers, VTK's
 * output window): messages and progress leave it only as Qt signals, which reach the log
 * panel and the status bar through queued connections when emitted off the GUI thread.
 * cancelled() reads an atomic flag set by the Cancel button (cancel()).
 */
class GuiReporter
  : public QObject
  , public parallax::Reporter
{
  Q_OBJECT

public:
  explicit GuiReporter(QObject* parent = nullptr);
  ~GuiReporter() override;

  void message(parallax::Severity severity, const std::string& text) override;
  void progress(double fraction, const std::string& label) override;
  bool cancelled() const override { return this->Cancelled.load(); }

  /** Ask the running operation to stop (it polls cancelled()). Thread-safe. */
  void cancel() { this->Cancelled = true; }
  /** Clear the cancel flag before the next operation starts. */
  void resetCancel() { this->Cancelled = false; }

  /** Every message so far as "severity: text" (tests and the log panel's history). */
  QStringList history() const;

signals:
  /** severity is a parallax::Severity value. */
  void messageReported(int severity, const QString& text);
  /** fraction in [0, 1]. */
  void progressReported(double fraction, const QString& label);

private:
  std::atomic<bool> Cancelled{ false };
  mutable std::mutex Mutex;
  QStringList History;
  // Progress throttling: readers may send thousands of events; the GUI needs ~50 a second.
  QString LastLabel;
  double LastFraction = -1.0;
  std::chrono::steady_clock::time_point LastEmit;
};
} // namespace gui
} // namespace parallax

#endif
