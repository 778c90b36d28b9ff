// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxHrtfAnalysis_h
#define pxHrtfAnalysis_h

#include "ParallaxAcousticsModule.h"

#include <vector>

namespace parallax
{
class HrtfSet;

/**
 * Interaural cues of head-related impulse responses (or of any pair of ear signals).
 * Sign conventions: ITD = arrival at the right ear - arrival at the left ear (positive for a
 * source on the left, positive SOFA azimuth); ILD = level left - level right in dB (positive
 * for a source on the left).
 */
struct PARALLAXACOUSTICS_EXPORT HrtfAnalysis
{
  /**
   * ITD in seconds by cross-correlation of both signals after a 750 Hz low-pass (4th-order
   * Butterworth), lag of the maximum refined by parabolic interpolation, searched over
   * +-maxLag seconds.
   */
  static double itdCrossCorrelation(const float* left,
    const float* right,
    int n,
    double sampleRate,
    double cutoffHz = 750.0,
    double maxLag = 1.0e-3);
  /** ITD in seconds from the onsets: first crossing of thresholdDb below each ear's peak. */
  static double itdOnset(const float* left,
    const float* right,
    int n,
    double sampleRate,
    double thresholdDb = -20.0);
  /** Onset (in samples, sub-sample by linear interpolation) at thresholdDb below the peak. */
  static double onset(const float* x, int n, double thresholdDb = -20.0);
  /** ILD in dB per octave band: energy in [fc/sqrt2, fc*sqrt2) of both spectra. */
  static std::vector<double> ildOctaveBands(const float* left,
    const float* right,
    int n,
    double sampleRate,
    const std::vector<double>& centres);
  /** The octave centres 125 Hz .. 16 kHz. */
  static std::vector<double> octaveCentres();
  /**
   * Woodworth's spherical-head ITD for a far source, in seconds, with the sign convention
   * above: (a/c) (theta + sin theta) with the lateral angle theta = asin(sin(az) cos(el)).
   */
  static double woodworthItd(double azimuthDeg,
    double elevationDeg,
    double radius = 0.0875,
    double speedOfSound = 343.0);

  /** Per-direction cues of a whole set (same order as set.directions()). */
  struct Result
  {
    std::vector<double> ItdCrossCorrelation; // seconds
    std::vector<double> ItdOnset;            // seconds
    std::vector<double> Centres;             // octave centres, Hz
    std::vector<std::vector<double>> Ild;    // [direction][band], dB
    double maxAbsItdCrossCorrelation() const;
    double maxAbsItdOnset() const;
    /** Largest |ILD| over all directions, per band. */
    std::vector<double> maxAbsIld() const;
  };
  static Result analyze(const HrtfSet& set);
};
} // namespace parallax

#endif
