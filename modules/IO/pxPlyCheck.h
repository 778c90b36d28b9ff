// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxPlyCheck_h
#define pxPlyCheck_h

#include "ParallaxIOModule.h"

#include <string>

namespace parallax
{
/**
 * Checks a PLY file's header and, for binary files, that the data is at least as long as
 * the header requires (lists counted at their announced minimum). vtkPLYReader in VTK 9.1
 * corrupts the heap on a truncated binary file, so the registry runs this first.
 * Returns "" or the problem.
 */
PARALLAXIO_EXPORT std::string checkPlyFile(const std::string& path);
} // namespace parallax

#endif
