// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxError_h
#define pxError_h

#include "ParallaxCoreModule.h"

#include <stdexcept>
#include <string>

namespace parallax
{
/**
 * The one exception type of Parallax. It carries the file (or JSON path, or other
 * subject) that the failure concerns and a human-readable reason; what() is
 * "subject: reason", the single line that the CLI prints on stderr and the GUI shows in
 * its error dialog.
 */
class PARALLAXCORE_EXPORT Error : public std::runtime_error
{
public:
  Error(std::string subject, std::string reason)
    : std::runtime_error(subject.empty() ? reason : subject + ": " + reason)
    , Subject(std::move(subject))
    , Reason(std::move(reason))
  {
  }

  const std::string& subject() const noexcept { return this->Subject; }
  const std::string& reason() const noexcept { return this->Reason; }

private:
  std::string Subject;
  std::string Reason;
};
} // namespace parallax

#endif
