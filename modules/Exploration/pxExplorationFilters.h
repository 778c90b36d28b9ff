// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxExplorationFilters_h
#define pxExplorationFilters_h

#include "ParallaxExplorationModule.h"

namespace parallax
{
/**
 * Add the exploration filters to FilterRegistry::instance() (scene files, `parallax apply`,
 * the GUI's Filters menu): "clip_box", keep the part of the data inside (or outside) an
 * axis-aligned box (vtkBox with vtkTableBasedClipDataSet), next to the built-in plane clip.
 * Idempotent; also done when the library is loaded.
 */
PARALLAXEXPLORATION_EXPORT void registerExplorationFilters();
} // namespace parallax

#endif
