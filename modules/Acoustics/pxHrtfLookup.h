// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxHrtfLookup_h
#define pxHrtfLookup_h

#include "ParallaxAcousticsModule.h"

#include "pxHrtfSet.h"

#include <array>
#include <vector>

namespace parallax
{
/**
 * Direction lookup with interpolation that does not comb-filter: every measured HRIR is split
 * into a minimum-phase response (same magnitude, from the real cepstrum) and a delay (the
 * onset at -20 dB below the peak of the measured IR less that of the minimum-phase one, per
 * ear, in fractional samples). Between measured directions the minimum-phase responses and
 * the delays are interpolated separately with the same weights; the renderer reinserts the
 * delay with a fractional delay line, response() with an exact frequency-domain shift.
 *
 * Weights: the three measured directions nearest (great circle) to the query, w_i proportional
 * to 1/theta_i - 1/theta_4 (theta_4 = the fourth nearest), normalised. They are continuous in
 * the direction (a neighbour enters and leaves with weight 0) and exact at measured points.
 */
class PARALLAXACOUSTICS_EXPORT HrtfLookup
{
public:
  explicit HrtfLookup(const HrtfSet& set);

  struct Weights
  {
    std::array<int, 3> Index{ { 0, 0, 0 } };
    std::array<float, 3> Weight{ { 0, 0, 0 } };
    int Count = 0;
  };

  const HrtfSet& set() const { return this->Set; }
  double sampleRate() const { return this->Set.sampleRate(); }
  int size() const { return this->Set.size(); }
  /** Length of the minimum-phase (time-aligned) responses. */
  int alignedTaps() const { return this->AlignedTaps; }
  const float* alignedIr(int index, int ear) const;
  /** The delay taken out of direction index's IR for ear, in samples. */
  double delay(int index, int ear) const { return this->Delays[2 * index + ear]; }

  /** Interpolation weights for azimuth/elevation in degrees (SOFA convention). */
  Weights weights(double azimuth, double elevation) const;
  /** Interpolated aligned responses (alignedTaps() floats each) and delays in samples. */
  void interpolate(double azimuth,
    double elevation,
    float* left,
    float* right,
    double& delayLeft,
    double& delayRight) const;
  /**
   * The full interpolated HRIR for ear with the delay put back (n samples; the measured IR
   * itself at measured directions), delayed by a further extraDelay samples (may be negative
   * down to minus the IR's own delay).
   */
  std::vector<float> response(double azimuth,
    double elevation,
    int ear,
    int n,
    double extraDelay = 0) const;

private:
  HrtfSet Set;
  int AlignedTaps = 0;
  std::vector<float> Aligned;
  std::vector<double> Delays;
  std::vector<double> Unit; // x, y, z per direction
  // Candidate neighbours per 5-degree cell (azimuth x elevation).
  std::vector<std::array<int, 16>> Cells;
};
} // namespace parallax

#endif
