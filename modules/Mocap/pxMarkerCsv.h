// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxMarkerCsv_h
#define pxMarkerCsv_h

#include "ParallaxMocapModule.h"
#include "pxMarkerTrial.h"

#include <string>
#include <vector>

namespace parallax
{
/**
 * Marker CSV: an optional first line "# parallax-markers units=mm rate=100 first_frame=1",
 * then the header row `frame,time,<label>_x,<label>_y,<label>_z,...` and one row per frame;
 * an empty cell is an invalid sample. Without the comment line the rate comes from the time
 * column and the units are "mm". Labels with commas or quotes are quoted ("a,b"_x).
 */
PARALLAXMOCAP_EXPORT MarkerTrial readMarkerCsv(const std::string& path,
  std::vector<std::string>* warnings = nullptr);

/**
 * The header sniff that tells a marker CSV from any other CSV (used by the reader registry):
 * true when the first line (after an optional UTF-8 byte-order mark) starts with
 * "# parallax-markers", or when it is a header row whose first two columns are `frame` and
 * `time` followed by at least one triple `<label>_x,<label>_y,<label>_z` with the same label
 * in each triple and nothing else. Only the first line is read; false for unreadable files.
 */
PARALLAXMOCAP_EXPORT bool isMarkerCsv(const std::string& path);

/** Write trial as marker CSV (atomically), the comment line included. */
PARALLAXMOCAP_EXPORT void writeMarkerCsv(const std::string& path, const MarkerTrial& trial);
} // namespace parallax

#endif
