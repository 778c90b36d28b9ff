// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxTrcFile_h
#define pxTrcFile_h

#include "ParallaxMocapModule.h"
#include "pxMarkerTrial.h"

#include <map>
#include <string>
#include <vector>

namespace parallax
{
/** The header of a TRC file (line 2 keys, line 3 values: DataRate, NumFrames, Units, ...). */
struct PARALLAXMOCAP_EXPORT TrcHeader
{
  std::string PathFileType;
  std::map<std::string, std::string> Fields;
  /** NumFrames and NumMarkers as the header states them (the data may hold fewer rows). */
  long long DeclaredFrames = 0;
  long long DeclaredMarkers = 0;
};

/**
 * Read a TRC file (OpenSim / Motion Analysis): tabs or spaces, trailing tabs, variable-width
 * rows (missing trailing markers), blank cells = missing (NaN), fewer rows than NumFrames
 * (warning "trc-fewer-rows"), units mm or m (kept in Units). Throws parallax::Error naming the
 * file and the reason (truncated header, bad number with its line).
 */
PARALLAXMOCAP_EXPORT MarkerTrial readTrc(const std::string& path,
  std::vector<std::string>* warnings = nullptr,
  TrcHeader* header = nullptr);

/** Write trial as a tab-separated TRC file (atomically); invalid samples are blank cells. */
PARALLAXMOCAP_EXPORT void writeTrc(const std::string& path, const MarkerTrial& trial);
} // namespace parallax

#endif
