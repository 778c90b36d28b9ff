// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxAtomicFile_h
#define pxAtomicFile_h

#include "ParallaxCoreModule.h"

#include <functional>
#include <string>

namespace parallax
{
/**
 * Save without ever destroying the old file: write writes the new content to a temporary
 * file in the same folder (so rename stays on one file system), which is flushed with fsync
 * and renamed over path only when write succeeded. On any failure the temporary file is
 * removed, the old file is untouched, and parallax::Error names path and the reason.
 */
PARALLAXCORE_EXPORT void writeFileAtomically(const std::string& path,
  const std::function<void(const std::string& tempPath)>& write);

/** Convenience: atomically replace path with content. */
PARALLAXCORE_EXPORT void writeTextAtomically(const std::string& path, const std::string& content);
} // namespace parallax

#endif
