// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxCrosstalkProcessor_h
#define pxCrosstalkProcessor_h

#include "ParallaxAcousticsModule.h"

#include "pxCrosstalkCanceller.h"
#include "pxPartitionedConvolver.h"

#include <array>

namespace parallax
{
/**
 * Applies crosstalk-cancellation filters block by block: binaural input (left, right ear) to
 * the two loudspeaker feeds, y_s = sum_e C[s][e] * x_e, by partitioned convolution (one FDL
 * per input). setFilters() while running (filters recomputed from a tracked head) crossfades
 * to the new filters over the next block.
 */
class PARALLAXACOUSTICS_EXPORT CrosstalkProcessor
{
public:
  CrosstalkProcessor(int blockSize, int maxTaps);
  void setFilters(const CrosstalkCanceller::Filters& filters);
  /** Partition spectra of the four filters, [speaker][ear], spectrumSize() values each. */
  using Spectra = std::array<std::array<AlignedComplex, 2>, 2>;
  /**
   * Crossfade to filters given as partition spectra (PartitionedConvolver::filterSpectrum of
   * each C[s][e] for this block size and length, made elsewhere, e.g. on a worker thread) over
   * the next block: the vectors are swapped in, spectra gets the old storage back; nothing is
   * allocated or transformed (safe in an audio callback).
   */
  void swapFilters(Spectra& spectra);
  int spectrumSize() const { return this->Input[0].spectrumSize(); }
  void process(const float* left, const float* right, float* speakerLeft, float* speakerRight);
  int blockSize() const { return this->Input[0].blockSize(); }

private:
  PartitionedConvolver Input[2];
  AlignedComplex Current[2][2];
  AlignedComplex Next[2][2];
  bool HasFilters = false;
  bool Fading = false;
  AlignedComplex Acc;
  AlignedFloats A, B;
};
} // namespace parallax

#endif
