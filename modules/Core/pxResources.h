// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxResources_h
#define pxResources_h

#include "ParallaxCoreModule.h"

#include <string>

namespace parallax
{
/** Parallax's version ("0.1.0"). */
PARALLAXCORE_EXPORT const char* version();

/** The folder of the running executable (from /proc/self/exe). */
PARALLAXCORE_EXPORT std::string executableDir();

/**
 * Find a bundled data file (relative to data/, e.g. "demo/demo.parallax.json"): first
 * $PARALLAX_DATA_DIR, then the installed share/parallax next to the executable, then the
 * source tree the build came from. Throws parallax::Error listing the places it looked.
 */
PARALLAXCORE_EXPORT std::string findDataFile(const std::string& relative);

/** The bundled demo scene. */
PARALLAXCORE_EXPORT std::string demoScenePath();
} // namespace parallax

#endif
