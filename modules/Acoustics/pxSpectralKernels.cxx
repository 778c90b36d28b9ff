// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxSpectralKernels.h"

#include <atomic>
#include <cmath>

#if defined(__x86_64__) && defined(__GNUC__)
#define PX_HAVE_AVX2_KERNELS 1
#include <immintrin.h>
#define PX_AVX2 __attribute__((target("avx2,fma")))
#endif

namespace parallax
{
namespace spectral
{
namespace
{
bool cpuHasAvx2()
{
#ifdef PX_HAVE_AVX2_KERNELS
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  return false;
#endif
}

const bool CpuAvx2 = cpuHasAvx2();
std::atomic<bool> UseAvx2{ CpuAvx2 };

// ---- Portable versions (the reference) ----

void macGeneric(const float* __restrict xf,
  const float* __restrict hf,
  float* __restrict af,
  int nb)
{
  for (int b = 0; b < nb; ++b)
  {
    const float xr = xf[2 * b], xi = xf[2 * b + 1], hr = hf[2 * b], hi = hf[2 * b + 1];
    af[2 * b] += xr * hr - xi * hi;
    af[2 * b + 1] += xr * hi + xi * hr;
  }
}

// The weighted sum's loops, inlined into a portable and an AVX2 + FMA caller below so the
// compiler vectorises them for each target.
__attribute__((always_inline)) inline void weightedSumBody(float* __restrict o,
  const float* __restrict b0,
  const float* __restrict b1,
  const float* __restrict b2,
  float g0,
  float g1,
  float g2,
  int count,
  std::size_t n)
{
  if (count >= 3)
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      o[i] = g0 * b0[i] + g1 * b1[i] + g2 * b2[i];
    }
  }
  else if (count == 2)
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      o[i] = g0 * b0[i] + g1 * b1[i];
    }
  }
  else if (count == 1)
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      o[i] = g0 * b0[i];
    }
  }
  else
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      o[i] = 0.0f;
    }
  }
}

void weightedSumGeneric(float* __restrict o,
  const float* __restrict b0,
  const float* __restrict b1,
  const float* __restrict b2,
  float g0,
  float g1,
  float g2,
  int count,
  std::size_t n)
{
  weightedSumBody(o, b0, b1, b2, g0, g1, g2, count, n);
}

inline float lagrange(float f, float xm1, float x0, float x1, float x2)
{
  const float fp1 = f + 1.0f, fm1 = f - 1.0f, fm2 = f - 2.0f;
  return -f * fm1 * fm2 * (1.0f / 6.0f) * xm1 + fp1 * fm1 * fm2 * 0.5f * x0 -
         fp1 * f * fm2 * 0.5f * x1 + fp1 * f * fm1 * (1.0f / 6.0f) * x2;
}

void lagrangeGeneric(const float* segment, float* out, int from, int n, double offset, double slope)
{
  for (int i = from; i < n; ++i)
  {
    const double c = offset + slope * i;
    const double fl = std::floor(c);
    const int m = i + static_cast<int>(fl);
    out[i] = lagrange(
      static_cast<float>(c - fl), segment[m - 1], segment[m], segment[m + 1], segment[m + 2]);
  }
}

#ifdef PX_HAVE_AVX2_KERNELS
// ---- AVX2 + FMA versions: 4 interleaved complex bins (8 floats) per vector ----

// x * h on interleaved complex: with hr = (hr hr ...), hi = (hi hi ...), xs = x with re/im
// swapped, x h = addsub(x hr, xs hi); the two products are summed over the partitions first.
PX_AVX2 void macAvx2(const std::complex<float>* const* x,
  const std::complex<float>* h,
  std::size_t hStride,
  int partitions,
  int bins,
  std::complex<float>* acc)
{
  const int vectorBins = bins & ~3;
  for (int b = 0; b < vectorBins; b += 4)
  {
    __m256 p = _mm256_setzero_ps(), q = _mm256_setzero_ps();
    for (int k = 0; k < partitions; ++k)
    {
      const __m256 xv = _mm256_loadu_ps(reinterpret_cast<const float*>(x[k] + b));
      const __m256 hv = _mm256_loadu_ps(
        reinterpret_cast<const float*>(h + static_cast<std::size_t>(k) * hStride + b));
      p = _mm256_fmadd_ps(xv, _mm256_moveldup_ps(hv), p);
      q = _mm256_fmadd_ps(_mm256_permute_ps(xv, 0xB1), _mm256_movehdup_ps(hv), q);
    }
    float* a = reinterpret_cast<float*>(acc + b);
    _mm256_storeu_ps(a, _mm256_add_ps(_mm256_loadu_ps(a), _mm256_addsub_ps(p, q)));
  }
  for (int k = 0; k < partitions && vectorBins < bins; ++k)
  {
    macGeneric(reinterpret_cast<const float*>(x[k] + vectorBins),
      reinterpret_cast<const float*>(h + static_cast<std::size_t>(k) * hStride + vectorBins),
      reinterpret_cast<float*>(acc + vectorBins),
      bins - vectorBins);
  }
}

PX_AVX2 void mac2Avx2(const std::complex<float>* const* x,
  const std::complex<float>* h1,
  const std::complex<float>* h2,
  std::size_t hStride,
  int partitions,
  int bins,
  std::complex<float>* acc1,
  std::complex<float>* acc2)
{
  const int vectorBins = bins & ~3;
  for (int b = 0; b < vectorBins; b += 4)
  {
    __m256 p1 = _mm256_setzero_ps(), q1 = _mm256_setzero_ps();
    __m256 p2 = _mm256_setzero_ps(), q2 = _mm256_setzero_ps();
    for (int k = 0; k < partitions; ++k)
    {
      const std::size_t o = static_cast<std::size_t>(k) * hStride + b;
      const __m256 xv = _mm256_loadu_ps(reinterpret_cast<const float*>(x[k] + b));
      const __m256 xs = _mm256_permute_ps(xv, 0xB1);
      const __m256 g1 = _mm256_loadu_ps(reinterpret_cast<const float*>(h1 + o));
      const __m256 g2 = _mm256_loadu_ps(reinterpret_cast<const float*>(h2 + o));
      p1 = _mm256_fmadd_ps(xv, _mm256_moveldup_ps(g1), p1);
      q1 = _mm256_fmadd_ps(xs, _mm256_movehdup_ps(g1), q1);
      p2 = _mm256_fmadd_ps(xv, _mm256_moveldup_ps(g2), p2);
      q2 = _mm256_fmadd_ps(xs, _mm256_movehdup_ps(g2), q2);
    }
    float* a1 = reinterpret_cast<float*>(acc1 + b);
    float* a2 = reinterpret_cast<float*>(acc2 + b);
    _mm256_storeu_ps(a1, _mm256_add_ps(_mm256_loadu_ps(a1), _mm256_addsub_ps(p1, q1)));
    _mm256_storeu_ps(a2, _mm256_add_ps(_mm256_loadu_ps(a2), _mm256_addsub_ps(p2, q2)));
  }
  for (int k = 0; k < partitions && vectorBins < bins; ++k)
  {
    const std::size_t o = static_cast<std::size_t>(k) * hStride + vectorBins;
    const float* xf = reinterpret_cast<const float*>(x[k] + vectorBins);
    macGeneric(xf,
      reinterpret_cast<const float*>(h1 + o),
      reinterpret_cast<float*>(acc1 + vectorBins),
      bins - vectorBins);
    macGeneric(xf,
      reinterpret_cast<const float*>(h2 + o),
      reinterpret_cast<float*>(acc2 + vectorBins),
      bins - vectorBins);
  }
}

// The portable loops compiled for AVX2 + FMA (GCC vectorises them 8 wide at -O3).
PX_AVX2 void weightedSumAvx2(float* __restrict o,
  const float* __restrict b0,
  const float* __restrict b1,
  const float* __restrict b2,
  float g0,
  float g1,
  float g2,
  int count,
  std::size_t n)
{
  weightedSumBody(o, b0, b1, b2, g0, g1, g2, count, n);
}

// Eight outputs per step: the positions in double (two vectors of four, exact fractions
// also for large delay ramps), their integer parts index four gathers, the rest in float.
PX_AVX2 void lagrangeAvx2(const float* segment, float* out, int n, double offset, double slope)
{
  const __m256d iota = _mm256_setr_pd(0, 1, 2, 3);
  const __m256i iotaInt = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256 one = _mm256_set1_ps(1.0f), two = _mm256_set1_ps(2.0f);
  const __m256 sixth = _mm256_set1_ps(1.0f / 6.0f), half = _mm256_set1_ps(0.5f);
  const __m256d vOffset = _mm256_set1_pd(offset), vSlope = _mm256_set1_pd(slope);
  int i = 0;
  for (; i + 8 <= n; i += 8)
  {
    const __m256d i0 = _mm256_add_pd(_mm256_set1_pd(static_cast<double>(i)), iota);
    const __m256d i1 = _mm256_add_pd(i0, _mm256_set1_pd(4.0));
    const __m256d c0 = _mm256_fmadd_pd(vSlope, i0, vOffset);
    const __m256d c1 = _mm256_fmadd_pd(vSlope, i1, vOffset);
    const __m256d fl0 = _mm256_floor_pd(c0), fl1 = _mm256_floor_pd(c1);
    const __m256 f = _mm256_set_m128(
      _mm256_cvtpd_ps(_mm256_sub_pd(c1, fl1)), _mm256_cvtpd_ps(_mm256_sub_pd(c0, fl0)));
    const __m256i m =
      _mm256_set_m128i(_mm256_cvttpd_epi32(fl1), _mm256_cvttpd_epi32(fl0)); // floor, exact
    // Index of x[m - 1].
    const __m256i j = _mm256_add_epi32(_mm256_add_epi32(m, iotaInt), _mm256_set1_epi32(i - 1));
    __m256 xm1, x0, x1, x2;
    const int first = _mm256_cvtsi256_si32(j);
    if (_mm256_movemask_epi8(
          _mm256_cmpeq_epi32(j, _mm256_add_epi32(_mm256_set1_epi32(first), iotaInt))) == -1)
    {
      // The usual case (the integer delay does not change within these eight samples):
      // the neighbours are contiguous, plain loads instead of gathers.
      xm1 = _mm256_loadu_ps(segment + first);
      x0 = _mm256_loadu_ps(segment + first + 1);
      x1 = _mm256_loadu_ps(segment + first + 2);
      x2 = _mm256_loadu_ps(segment + first + 3);
    }
    else
    {
      xm1 = _mm256_i32gather_ps(segment, j, 4);
      x0 = _mm256_i32gather_ps(segment + 1, j, 4);
      x1 = _mm256_i32gather_ps(segment + 2, j, 4);
      x2 = _mm256_i32gather_ps(segment + 3, j, 4);
    }
    const __m256 fp1 = _mm256_add_ps(f, one), fm1 = _mm256_sub_ps(f, one),
                 fm2 = _mm256_sub_ps(f, two);
    const __m256 a = _mm256_mul_ps(f, fm1);    // f (f - 1)
    const __m256 bq = _mm256_mul_ps(fp1, fm2); // (f + 1)(f - 2)
    // -f fm1 fm2 / 6 xm1 + fp1 fm1 fm2 / 2 x0 - fp1 f fm2 / 2 x1 + fp1 f fm1 / 6 x2
    __m256 y = _mm256_mul_ps(_mm256_mul_ps(a, fm2), _mm256_mul_ps(sixth, xm1));
    y = _mm256_fmsub_ps(_mm256_mul_ps(bq, fm1), _mm256_mul_ps(half, x0), y);
    y = _mm256_fnmadd_ps(_mm256_mul_ps(bq, f), _mm256_mul_ps(half, x1), y);
    y = _mm256_fmadd_ps(_mm256_mul_ps(a, fp1), _mm256_mul_ps(sixth, x2), y);
    _mm256_storeu_ps(out + i, y);
  }
  lagrangeGeneric(segment, out, i, n, offset, slope);
}
#endif
}

bool vectorised()
{
  return UseAvx2.load(std::memory_order_relaxed);
}

bool setVectorised(bool on)
{
  return UseAvx2.exchange(on && CpuAvx2);
}

void multiplyAccumulate(const std::complex<float>* const* x,
  const std::complex<float>* h,
  std::size_t hStride,
  int partitions,
  int bins,
  std::complex<float>* acc)
{
#ifdef PX_HAVE_AVX2_KERNELS
  if (vectorised())
  {
    macAvx2(x, h, hStride, partitions, bins, acc);
    return;
  }
#endif
  for (int k = 0; k < partitions; ++k)
  {
    macGeneric(reinterpret_cast<const float*>(x[k]),
      reinterpret_cast<const float*>(h + static_cast<std::size_t>(k) * hStride),
      reinterpret_cast<float*>(acc),
      bins);
  }
}

void multiplyAccumulate2(const std::complex<float>* const* x,
  const std::complex<float>* h1,
  const std::complex<float>* h2,
  std::size_t hStride,
  int partitions,
  int bins,
  std::complex<float>* acc1,
  std::complex<float>* acc2)
{
#ifdef PX_HAVE_AVX2_KERNELS
  if (vectorised())
  {
    mac2Avx2(x, h1, h2, hStride, partitions, bins, acc1, acc2);
    return;
  }
#endif
  multiplyAccumulate(x, h1, hStride, partitions, bins, acc1);
  multiplyAccumulate(x, h2, hStride, partitions, bins, acc2);
}

void weightedSum(float* o,
  const float* b0,
  const float* b1,
  const float* b2,
  float g0,
  float g1,
  float g2,
  int count,
  std::size_t n)
{
#ifdef PX_HAVE_AVX2_KERNELS
  if (vectorised())
  {
    weightedSumAvx2(o, b0, b1, b2, g0, g1, g2, count, n);
    return;
  }
#endif
  weightedSumGeneric(o, b0, b1, b2, g0, g1, g2, count, n);
}

void lagrangeRamp(const float* segment, float* out, int n, double offset, double slope)
{
#ifdef PX_HAVE_AVX2_KERNELS
  if (vectorised())
  {
    lagrangeAvx2(segment, out, n, offset, slope);
    return;
  }
#endif
  lagrangeGeneric(segment, out, 0, n, offset, slope);
}
} // namespace spectral
} // namespace parallax
