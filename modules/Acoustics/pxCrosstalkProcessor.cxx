// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxCrosstalkProcessor.h"

#include "pxError.h"

#include <algorithm>

namespace parallax
{
CrosstalkProcessor::CrosstalkProcessor(int blockSize, int maxTaps)
  : Input{ PartitionedConvolver(blockSize, maxTaps), PartitionedConvolver(blockSize, maxTaps) }
{
  const auto size = static_cast<std::size_t>(this->Input[0].spectrumSize());
  for (int s = 0; s < 2; ++s)
  {
    for (int e = 0; e < 2; ++e)
    {
      this->Current[s][e].assign(size, { 0.0f, 0.0f });
      this->Next[s][e].assign(size, { 0.0f, 0.0f });
    }
  }
  this->Acc.assign(static_cast<std::size_t>(this->Input[0].bins()), { 0.0f, 0.0f });
  this->A.assign(static_cast<std::size_t>(blockSize), 0.0f);
  this->B.assign(static_cast<std::size_t>(blockSize), 0.0f);
}

void CrosstalkProcessor::setFilters(const CrosstalkCanceller::Filters& filters)
{
  auto& target = this->HasFilters ? this->Next : this->Current;
  if (this->HasFilters && this->Fading)
  {
    for (int s = 0; s < 2; ++s)
    {
      for (int e = 0; e < 2; ++e)
      {
        std::swap(this->Current[s][e], this->Next[s][e]);
      }
    }
  }
  for (int s = 0; s < 2; ++s)
  {
    for (int e = 0; e < 2; ++e)
    {
      const auto& c = filters.C[s][e];
      this->Input[0].filterSpectrum(c.data(), static_cast<int>(c.size()), target[s][e].data());
    }
  }
  this->Fading = this->HasFilters;
  this->HasFilters = true;
}

void CrosstalkProcessor::swapFilters(Spectra& spectra)
{
  for (int s = 0; s < 2; ++s)
  {
    for (int e = 0; e < 2; ++e)
    {
      if (spectra[s][e].size() != this->Current[s][e].size())
      {
        throw Error("crosstalk cancellation", "filter spectra of the wrong size");
      }
    }
  }
  if (this->HasFilters && this->Fading)
  {
    // A second update before the fade ran: the pending filters become the current ones.
    for (int s = 0; s < 2; ++s)
    {
      for (int e = 0; e < 2; ++e)
      {
        std::swap(this->Current[s][e], this->Next[s][e]);
      }
    }
  }
  auto& target = this->HasFilters ? this->Next : this->Current;
  for (int s = 0; s < 2; ++s)
  {
    for (int e = 0; e < 2; ++e)
    {
      std::swap(target[s][e], spectra[s][e]);
    }
  }
  this->Fading = this->HasFilters;
  this->HasFilters = true;
}

void CrosstalkProcessor::process(const float* left,
  const float* right,
  float* speakerLeft,
  float* speakerRight)
{
  const int n = this->blockSize();
  this->Input[0].pushInput(left);
  this->Input[1].pushInput(right);
  float* out[2] = { speakerLeft, speakerRight };
  for (int s = 0; s < 2; ++s)
  {
    if (!this->HasFilters)
    {
      std::fill(out[s], out[s] + n, 0.0f);
      continue;
    }
    std::fill(this->Acc.begin(), this->Acc.end(), std::complex<float>(0.0f, 0.0f));
    for (int e = 0; e < 2; ++e)
    {
      this->Input[e].accumulate(this->Current[s][e].data(), this->Acc.data());
    }
    this->Input[0].finish(this->Acc.data(), out[s]);
    if (this->Fading)
    {
      std::fill(this->Acc.begin(), this->Acc.end(), std::complex<float>(0.0f, 0.0f));
      for (int e = 0; e < 2; ++e)
      {
        this->Input[e].accumulate(this->Next[s][e].data(), this->Acc.data());
      }
      this->Input[0].finish(this->Acc.data(), this->B.data());
      for (int i = 0; i < n; ++i)
      {
        const float w = crossfadeIn(i, n);
        out[s][i] = (1.0f - w) * out[s][i] + w * this->B[static_cast<std::size_t>(i)];
      }
    }
  }
  if (this->Fading)
  {
    for (int s = 0; s < 2; ++s)
    {
      for (int e = 0; e < 2; ++e)
      {
        std::swap(this->Current[s][e], this->Next[s][e]);
      }
    }
    this->Fading = false;
  }
}
} // namespace parallax
