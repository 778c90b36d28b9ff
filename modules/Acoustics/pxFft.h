// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxFft_h
#define pxFft_h

#include "ParallaxAcousticsModule.h"

#include <complex>
#include <memory>

namespace parallax
{
/**
 * A real-to-complex FFT of one size (FFTW, single precision, planned once per size and shared;
 * execution is thread-safe). forward: n reals -> n/2+1 bins, unnormalised; inverse: n/2+1 bins
 * -> n reals, scaled by 1/n so inverse(forward(x)) == x. Buffers must be 64-byte aligned
 * (AlignedFloats / AlignedComplex).
 */
class PARALLAXACOUSTICS_EXPORT RealFft
{
public:
  explicit RealFft(int size);
  ~RealFft();
  RealFft(const RealFft&) = delete;
  RealFft& operator=(const RealFft&) = delete;

  int size() const { return this->Size; }
  int bins() const { return this->Size / 2 + 1; }
  void forward(const float* in, std::complex<float>* out) const;
  /** Destroys in (FFTW's c2r overwrites its input). */
  void inverse(std::complex<float>* in, float* out) const;

  struct Plans; // FFTW plans, defined in the .cxx

private:
  int Size;
  std::shared_ptr<Plans> P;
};
} // namespace parallax

#endif
