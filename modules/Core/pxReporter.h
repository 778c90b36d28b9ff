// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxReporter_h
#define pxReporter_h

#include "ParallaxCoreModule.h"

#include <atomic>
#include <iosfwd>
#include <mutex>
#include <string>

namespace parallax
{
enum class Severity
{
  Debug,
  Info,
  Warning,
  Error
};

PARALLAXCORE_EXPORT const char* severityName(Severity s);

/**
 * Where messages and progress go. The CLI reports to stderr (StreamReporter), the GUI to its
 * log panel and progress bar. Long operations poll cancelled() between steps.
 * Implementations must be safe to call from a worker thread.
 */
class PARALLAXCORE_EXPORT Reporter
{
public:
  virtual ~Reporter();
  virtual void message(Severity severity, const std::string& text) = 0;
  /** fraction in [0, 1]; label names the step ("Reading bunny.ply"). */
  virtual void progress(double fraction, const std::string& label);
  virtual bool cancelled() const;

  void info(const std::string& text) { this->message(Severity::Info, text); }
  void warning(const std::string& text) { this->message(Severity::Warning, text); }
  void error(const std::string& text) { this->message(Severity::Error, text); }
};

/** Writes "parallax: warning: text" lines to a stream; drops messages below a threshold. */
class PARALLAXCORE_EXPORT StreamReporter : public Reporter
{
public:
  explicit StreamReporter(std::ostream& stream, Severity threshold = Severity::Warning);
  void message(Severity severity, const std::string& text) override;
  void setThreshold(Severity threshold) { this->Threshold = threshold; }

private:
  std::ostream& Stream;
  Severity Threshold;
  std::mutex Mutex;
};

/** Discards everything; cancel() makes cancelled() true (used by tests and worker threads). */
class PARALLAXCORE_EXPORT NullReporter : public Reporter
{
public:
  void message(Severity, const std::string&) override {}
  bool cancelled() const override { return this->Cancelled.load(); }
  void cancel() { this->Cancelled = true; }

private:
  std::atomic<bool> Cancelled{ false };
};
} // namespace parallax

#endif
