// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxReporter.h"

#include <ostream>

namespace parallax
{
const char* severityName(Severity s)
{
  switch (s)
  {
    case Severity::Debug:
      return "debug";
    case Severity::Info:
      return "info";
    case Severity::Warning:
      return "warning";
    case Severity::Error:
      return "error";
  }
  return "unknown";
}

Reporter::~Reporter() = default;

void Reporter::progress(double, const std::string&) {}

bool Reporter::cancelled() const
{
  return false;
}

StreamReporter::StreamReporter(std::ostream& stream, Severity threshold)
  : Stream(stream)
  , Threshold(threshold)
{
}

void StreamReporter::message(Severity severity, const std::string& text)
{
  if (severity < this->Threshold)
  {
    return;
  }
  std::lock_guard<std::mutex> lock(this->Mutex);
  this->Stream << "parallax: " << severityName(severity) << ": " << text << '\n';
  this->Stream.flush();
}
} // namespace parallax
