// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxPartitionedConvolver_h
#define pxPartitionedConvolver_h

#include "ParallaxAcousticsModule.h"

#include "pxAlignedVector.h"
#include "pxFft.h"

#include <memory>
#include <vector>

namespace parallax
{
/**
 * Uniformly partitioned overlap-save convolution (UPOLS): the filter is cut into P partitions
 * of B taps, each transformed with a 2B-point FFT; every block of B input samples is
 * transformed once into a frequency-domain delay line (FDL) and the output block is the last
 * B samples of IFFT(sum_k X_{n-k} H_k). Latency: none beyond the block itself.
 *
 * setFilter() while running crossfades: the next block is computed with the old and the new
 * filter over the same input history and blended with cos^2 / sin^2 ramps over the block,
 * so switching filters gives no click.
 *
 * The lower-level calls (pushInput, accumulate, finish) let a renderer sum many sources'
 * spectra and run one inverse FFT for all of them.
 */
class PARALLAXACOUSTICS_EXPORT PartitionedConvolver
{
public:
  PartitionedConvolver(int blockSize, int maxFilterLength);

  int blockSize() const { return this->B; }
  int partitions() const { return this->P; }
  int bins() const { return this->B + 1; }
  /**
   * Number of complex values of one filter's partitioned spectrum: P partitions of B + 1 bins,
   * each starting on a 64-byte boundary (FFTW needs the planned alignment).
   */
  int spectrumSize() const { return this->P * this->Stride; }

  /** Partitioned spectrum of an FIR filter of n <= maxFilterLength taps into spectrum. */
  void filterSpectrum(const float* ir, int n, std::complex<float>* spectrum) const;
  /** Set the filter; from the second call on, the next block crossfades to it. */
  void setFilter(const float* ir, int n);
  /** Filter one block of blockSize() samples (in and out may be the same buffer). */
  void process(const float* in, float* out);
  void reset();

  /** Transform one input block into the FDL (drops the oldest partition). */
  void pushInput(const float* in);
  /**
   * pushInput() in two steps without a copy: prepareInput() returns where the next block's
   * blockSize() samples go (write them there), transformInput() transforms it into the FDL.
   */
  float* prepareInput();
  void transformInput();
  /** acc[b] += sum over partitions of FDL[k][b] * spectrum[k][b]; acc has bins() values. */
  void accumulate(const std::complex<float>* spectrum, std::complex<float>* acc) const;
  /**
   * Ask the CPU to fetch the FDL and the input window into the cache (a renderer calls it for
   * the next source while it works on this one: the state of hundreds of sources does not fit
   * the cache, and each is touched once per block).
   */
  void prefetch() const;
  /** accumulate() of two filters over the same FDL in one pass (a crossfade's old and new). */
  void accumulate2(const std::complex<float>* spectrum1,
    const std::complex<float>* spectrum2,
    std::complex<float>* acc1,
    std::complex<float>* acc2) const;
  /** Inverse transform of an accumulated spectrum: blockSize() output samples (acc destroyed). */
  void finish(std::complex<float>* acc, float* out) const;

private:
  void updateSlots() const; // Slots from Head (copies of a convolver stay valid)
  int B;
  int P;
  int Stride;
  std::shared_ptr<RealFft> Fft;
  AlignedFloats Window;   // last 2B input samples
  AlignedComplex Fdl;     // P x (B+1), ring
  int Head = 0;           // index of the newest partition in Fdl
  AlignedComplex Current; // filter spectra
  AlignedComplex Next;
  bool HasFilter = false;
  bool Fading = false;
  mutable AlignedFloats Scratch;
  AlignedComplex Acc, Acc2;
  AlignedFloats Out2;
  mutable std::vector<const std::complex<float>*> Slots; // FDL partitions, newest first
};

/** Prefetch hints (no effect on results) for bytes from data, one per 64-byte line. */
PARALLAXACOUSTICS_EXPORT void prefetchRange(const void* data, std::size_t bytes);

/** The cos^2 crossfade ramp of a block: fadeIn(i) = sin^2(pi/2 (i + 0.5) / n). */
PARALLAXACOUSTICS_EXPORT float crossfadeIn(int i, int n);
} // namespace parallax

#endif
