// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxCrosstalkProcessor_h
#define pxCrosstalkProcessor_h

#include "ParallaxAcousticsModule.h"

#include "pxCrosstalkCanceller.h"
#include "pxPartitionedConvolver.h"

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
