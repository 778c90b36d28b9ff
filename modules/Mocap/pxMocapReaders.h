// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxMocapReaders_h
#define pxMocapReaders_h

#include "ParallaxMocapModule.h"

namespace parallax
{
class ReaderRegistry;

/**
 * Add the motion-capture formats to registry (for `parallax info/render`, scene files and
 * the app's File > Open): C3D, TRC and BVH by extension, and marker CSV by a content sniff
 * (ReaderEntry::Sniff = isMarkerCsv): a `.csv` whose first line is "# parallax-markers ..." or
 * "frame,time,<label>_x,<label>_y,<label>_z,..." opens as a marker trial; any other `.csv`
 * goes to the other `.csv` readers (GDAL/OGR's geo CSV in a full build), whether they were
 * registered before or after, or, when there is none, fails with the reason. The readers'
 * checks report a bad file's own reason before the pipeline runs.
 */
PARALLAXMOCAP_EXPORT void registerMocapReaders(ReaderRegistry& registry);
} // namespace parallax

#endif
