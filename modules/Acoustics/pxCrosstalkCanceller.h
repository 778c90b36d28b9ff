// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxCrosstalkCanceller_h
#define pxCrosstalkCanceller_h

#include "ParallaxAcousticsModule.h"

#include <array>
#include <vector>

namespace parallax
{
class HrtfLookup;

/**
 * Crosstalk cancellation for two loudspeakers (seed V.2.5). The plant H(f) is the 2x2 matrix
 * of transfer functions O_{ear,speaker} (rows: left, right ear; columns: left, right
 * speaker); the filters C(f) map the binaural signal (left, right ear) to the loudspeaker
 * feeds so that H C ~ e^{-j w D} I (D = the modelling delay). Loudspeakers are taken as ideal
 * (L = R = 1 in the seed's notation).
 *
 * - closed form: C = (H^H H + beta(f) I)^-1 H^H e^{-j w D} per frequency, beta = Beta inside
 *   [BandLowHz, BandHighHz] and BetaOutside outside;
 * - iterative (the seed's compensation model): with K = O_LR O_RL / (O_LL O_RR), C =
 *   [[1/O_LL, -O_LR/(O_LL O_RR)], [-O_RL/(O_LL O_RR), 1/O_RR]] * sum_i K^i, the series summed
 *   term by term. It converges to 1/(1-K), i.e. to the unregularised inverse, only where
 *   |K| < 1; bins with |K| >= 1 (divergent) or without convergence get the regularised
 *   closed form instead and are counted.
 */
class PARALLAXACOUSTICS_EXPORT CrosstalkCanceller
{
public:
  /** Time-domain plant: Ir[ear][speaker], all of the same length, at SampleRate. */
  struct Plant
  {
    double SampleRate = 0;
    std::array<std::array<std::vector<float>, 2>, 2> Ir;
  };

  /** Loudspeaker layout and the listener's head relative to the calibrated position. */
  struct Geometry
  {
    /** Azimuths of the left and right loudspeaker (SOFA degrees, positive = left). */
    double LeftAzimuth = 30;
    double RightAzimuth = -30;
    double Elevation = 0;
    /** Loudspeaker distance from the calibrated head centre, metres. */
    double Distance = 2.0;
    /**
     * The head relative to the calibrated one: rotation yaw (about up, positive = turned
     * left), then pitch (about the turned left-right axis, positive = looking up), then roll
     * (about the view axis, positive = the top of the head towards the left shoulder), degrees, as
     * HeadKeyframe's T(p) Ry(yaw) Rx(pitch) Rz(roll); and the head centre's shift in the
     * calibrated head frame (front, left, up), metres.
     */
    double HeadYaw = 0;
    double HeadPitch = 0;
    double HeadRoll = 0;
    double ShiftFront = 0;
    double ShiftLeft = 0;
    double ShiftUp = 0;
    double SpeedOfSound = 343.0;
  };

  struct Settings
  {
    int Taps = 4096;
    double Beta = 1e-3;
    /** < 0: same as Beta. */
    double BetaOutside = -1;
    double BandLowHz = 0;
    double BandHighHz = 1e9;
    /** Samples; < 0: Taps / 2. */
    int ModellingDelay = -1;
    /** Iterative design: most terms of the series per bin. */
    int MaxTerms = 5000;
  };

  struct Filters
  {
    double SampleRate = 0;
    int Taps = 0;
    int ModellingDelay = 0;
    /** C[speaker][ear input]. */
    std::array<std::array<std::vector<float>, 2>, 2> C;
    /** Largest |C_ij(f)| over all bins and filters, dB. */
    double GainDb = 0;
    /** Iterative design only: bins with |K| >= 1, and bins where the series did not converge. */
    int DivergentBins = 0;
    int UnconvergedBins = 0;
    int Bins = 0;
  };

  struct Separation
  {
    std::vector<double> Frequency;
    std::vector<double> LeftDb;  // |S_LL| / |S_LR| at the left ear
    std::vector<double> RightDb; // |S_RR| / |S_RL| at the right ear
    double MeanDb = 0;           // mean of both ears over [lo, hi]
    double MinDb = 0;
  };

  /**
   * The plant of a geometry from HRTFs: each loudspeaker's direction in the moved head's frame
   * (interpolated HRTFs, so pitch and roll need measured elevations around it), the
   * propagation difference |s - c| - Distance and the gain Distance / |s - c| (s the
   * loudspeaker, c the moved head centre).
   */
  static Plant plant(const HrtfLookup& lookup, const Geometry& geometry, int taps);
  static Filters designClosedForm(const Plant& plant, const Settings& settings);
  static Filters designIterative(const Plant& plant, const Settings& settings);
  /** Channel separation of filters on a plant (FFT of 2 x Taps), averaged over [lo, hi] Hz. */
  static Separation separation(const Plant& plant,
    const Filters& filters,
    double lowHz = 400,
    double highHz = 16000);
};
} // namespace parallax

#endif
