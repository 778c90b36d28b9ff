// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxMarkerTrial_h
#define pxMarkerTrial_h

#include "ParallaxMocapModule.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace parallax
{
/**
 * The marker trajectories of one trial, as every motion-capture reader delivers them and
 * segment fitting, gap filling, export and the GUI consume them.
 *
 * Positions are stored frame-major in the file's length unit (Units): the position of marker m
 * in frame f is Positions[(f * markerCount() + m) * 3 + k], k = x, y, z. An invalid sample
 * (C3D residual < 0, blank TRC cell, ...) is NaN in all three coordinates, never zero.
 * Frame f (0-based) is the file's frame FirstFrame + f, at time f / Rate seconds.
 */
struct PARALLAXMOCAP_EXPORT MarkerTrial
{
  std::vector<std::string> Labels;
  /** One per label; empty strings where the file has none. */
  std::vector<std::string> Descriptions;
  /** Length unit of Positions ("mm", "m", ...). */
  std::string Units = "mm";
  /** Frames per second. */
  double Rate = 0.0;
  /** The file's number of the first frame (C3D and TRC count from 1). */
  long long FirstFrame = 1;
  std::size_t Frames = 0;
  std::vector<float> Positions;
  /**
   * Frames x markers (same order as Positions without k): the C3D residual (negative =
   * invalid); 0 for valid samples of formats without one. Empty if the reader has none.
   */
  std::vector<float> Residuals;
  /** Frames x markers: 1 where a sample was filled by gap filling (empty if nothing was). */
  std::vector<unsigned char> Filled;

  std::size_t markerCount() const { return this->Labels.size(); }
  /** Allocate Frames x markers samples, all invalid (NaN). */
  void resize(std::size_t frames, std::size_t markers);
  const float* position(std::size_t frame, std::size_t marker) const
  {
    return &this->Positions[(frame * this->markerCount() + marker) * 3];
  }
  float* position(std::size_t frame, std::size_t marker)
  {
    return &this->Positions[(frame * this->markerCount() + marker) * 3];
  }
  /** The sample is valid (not NaN). */
  bool valid(std::size_t frame, std::size_t marker) const;
  /** Index of a label (exact match), if present. */
  std::optional<std::size_t> markerIndex(const std::string& label) const;
  /** Seconds from the first frame. */
  double time(std::size_t frame) const
  {
    return this->Rate > 0.0 ? static_cast<double>(frame) / this->Rate : 0.0;
  }
};

/**
 * Read the markers of a C3D, TRC or marker-CSV file (chosen by extension; a .bvh gives its joint
 * positions by forward kinematics, End Sites as "<joint>_EndSite"). Throws
 * parallax::Error naming the file and the reason; warnings (file quirks) go to warnings when
 * given.
 */
PARALLAXMOCAP_EXPORT MarkerTrial readMarkerTrial(const std::string& path,
  std::vector<std::string>* warnings = nullptr);
} // namespace parallax

#endif
