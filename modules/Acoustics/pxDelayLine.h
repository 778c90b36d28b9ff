// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxDelayLine_h
#define pxDelayLine_h

#include "ParallaxAcousticsModule.h"

#include <vector>

namespace parallax
{
/**
 * A fractional delay line: a ring buffer read with third-order Lagrange interpolation (four
 * neighbouring samples). The delay may change every sample (a moving source: Doppler, no
 * clicks); it is clamped to [minimumDelay(), maxDelay].
 */
class PARALLAXACOUSTICS_EXPORT DelayLine
{
public:
  explicit DelayLine(int maxDelaySamples);

  /** Append n input samples. */
  void write(const float* in, int n);
  /**
   * Read n samples belonging to the last n written: out[i] is the input delayed by
   * d(i) = d0 + (d1 - d0) * (i + 1) / n samples (a linear ramp ending at d1).
   */
  void read(float* out, int n, double d0, double d1) const;
  /** The value of input sample "now - delay" (now = the last written sample). */
  float at(double delay) const;

  static constexpr double minimumDelay() { return 2.0; }
  double maxDelay() const { return this->MaxDelay; }
  void clear();

private:
  static constexpr int MirrorSize = 4096 + 256;
  float tap(double position) const;
  // The vectorised read (spectral::lagrangeRamp on a contiguous copy); false where the
  // per-sample read must run (clamped delays, the start of the stream, huge jumps).
  bool readSegment(float* out, int n, double d0, double d1) const;
  std::vector<float> Buffer;
  int Mask = 0;
  long long Written = 0;
  double MaxDelay = 0;
};
} // namespace parallax

#endif
