// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxSpectralKernels_h
#define pxSpectralKernels_h

#include "ParallaxAcousticsModule.h"

#include <complex>
#include <cstddef>

namespace parallax
{
/**
 * The inner loops of block processing, in two versions: portable C++ (the reference, what
 * every CPU runs) and AVX2 + FMA intrinsics, chosen once at load time from the CPU's feature
 * bits (__builtin_cpu_supports; the binary still runs on any x86-64). Both compute the same
 * sums in float; they differ by rounding only (FMA, summation order), which the tests bound.
 */
namespace spectral
{
/** Whether the AVX2 + FMA versions run. */
PARALLAXACOUSTICS_EXPORT bool vectorised();
/**
 * Use the AVX2 + FMA versions (where the CPU has them) or the portable ones; returns the
 * previous state. For tests and benchmarks that compare the two paths; not thread-safe
 * against running kernels.
 */
PARALLAXACOUSTICS_EXPORT bool setVectorised(bool on);

/**
 * acc[b] += sum over k < partitions of x[k][b] * h[k * hStride + b], b < bins: the complex
 * multiply-accumulate of uniformly partitioned convolution over all partitions at once
 * (acc is read and written once per bin, not once per partition).
 */
PARALLAXACOUSTICS_EXPORT void multiplyAccumulate(const std::complex<float>* const* x,
  const std::complex<float>* h,
  std::size_t hStride,
  int partitions,
  int bins,
  std::complex<float>* acc);

/**
 * The same for two filters over the same inputs (a crossfade's old and new filter):
 * acc1 += sum x h1, acc2 += sum x h2, reading x once.
 */
PARALLAXACOUSTICS_EXPORT void multiplyAccumulate2(const std::complex<float>* const* x,
  const std::complex<float>* h1,
  const std::complex<float>* h2,
  std::size_t hStride,
  int partitions,
  int bins,
  std::complex<float>* acc1,
  std::complex<float>* acc2);

/** o[i] = sum over s < count (0..3) of g[s] * b[s][i], i < n. */
PARALLAXACOUSTICS_EXPORT void weightedSum(float* o,
  const float* b0,
  const float* b1,
  const float* b2,
  float g0,
  float g1,
  float g2,
  int count,
  std::size_t n);

/**
 * Third-order Lagrange interpolation of a contiguous signal at the positions
 * i + offset + slope * i, i < n (out[i]; the four neighbours x[m-1..m+2] of m = floor(pos)):
 * a fractional delay line's read with a linearly ramped delay. The caller makes sure every
 * position is at least 1 and at most length - 3 of segment.
 */
PARALLAXACOUSTICS_EXPORT void lagrangeRamp(const float* segment,
  float* out,
  int n,
  double offset,
  double slope);
} // namespace spectral
} // namespace parallax

#endif
