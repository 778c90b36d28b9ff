// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxPartitionedConvolver.h"

#include "pxError.h"
#include "pxSpectralKernels.h"

#include <algorithm>
#include <cmath>

namespace parallax
{
void prefetchRange(const void* data, std::size_t bytes)
{
  const char* p = static_cast<const char*>(data);
  for (std::size_t i = 0; i < bytes; i += 64)
  {
    __builtin_prefetch(p + i);
  }
}

float crossfadeIn(int i, int n)
{
  const double s = std::sin(1.57079632679489662 * (i + 0.5) / n);
  return static_cast<float>(s * s);
}

PartitionedConvolver::PartitionedConvolver(int blockSize, int maxFilterLength)
  : B(blockSize)
{
  if (blockSize < 8 || blockSize > 65536 || (blockSize & (blockSize - 1)) != 0)
  {
    throw Error("convolution",
      "block size must be a power of two from 8 to 65536, got " + std::to_string(blockSize));
  }
  if (maxFilterLength < 1)
  {
    throw Error("convolution", "filter length must be positive");
  }
  this->P = (maxFilterLength + blockSize - 1) / blockSize;
  this->Stride = ((blockSize + 1 + 7) / 8) * 8;
  this->Fft = std::make_shared<RealFft>(2 * blockSize);
  this->Window.assign(static_cast<std::size_t>(2 * blockSize), 0.0f);
  this->Fdl.assign(static_cast<std::size_t>(this->spectrumSize()), { 0.0f, 0.0f });
  this->Current.assign(this->Fdl.size(), { 0.0f, 0.0f });
  this->Next.assign(this->Fdl.size(), { 0.0f, 0.0f });
  this->Scratch.assign(static_cast<std::size_t>(2 * blockSize), 0.0f);
  this->Acc.assign(static_cast<std::size_t>(this->bins()), { 0.0f, 0.0f });
  this->Acc2.assign(this->Acc.size(), { 0.0f, 0.0f });
  this->Out2.assign(static_cast<std::size_t>(blockSize), 0.0f);
  this->Slots.resize(static_cast<std::size_t>(this->P));
}

void PartitionedConvolver::updateSlots() const
{
  for (int k = 0; k < this->P; ++k)
  {
    this->Slots[static_cast<std::size_t>(k)] =
      this->Fdl.data() + static_cast<std::size_t>((this->Head + k) % this->P) * this->Stride;
  }
}

void PartitionedConvolver::filterSpectrum(const float* ir,
  int n,
  std::complex<float>* spectrum) const
{
  if (n > this->P * this->B || n < 0)
  {
    throw Error("convolution",
      "filter of " + std::to_string(n) + " taps is longer than the " +
        std::to_string(this->P * this->B) + " this convolver was made for");
  }
  for (int k = 0; k < this->P; ++k)
  {
    std::fill(this->Scratch.begin(), this->Scratch.end(), 0.0f);
    const int begin = k * this->B;
    const int end = std::min(n, begin + this->B);
    for (int i = begin; i < end; ++i)
    {
      this->Scratch[static_cast<std::size_t>(i - begin)] = ir[i];
    }
    this->Fft->forward(this->Scratch.data(), spectrum + static_cast<std::size_t>(k) * this->Stride);
  }
}

void PartitionedConvolver::setFilter(const float* ir, int n)
{
  if (!this->HasFilter)
  {
    this->filterSpectrum(ir, n, this->Current.data());
    this->HasFilter = true;
    return;
  }
  if (this->Fading)
  {
    // A second update before the fade ran: the pending filter becomes the current one.
    std::swap(this->Current, this->Next);
  }
  this->filterSpectrum(ir, n, this->Next.data());
  this->Fading = true;
}

void PartitionedConvolver::reset()
{
  std::fill(this->Window.begin(), this->Window.end(), 0.0f);
  std::fill(this->Fdl.begin(), this->Fdl.end(), std::complex<float>(0.0f, 0.0f));
  this->Head = 0;
}

void PartitionedConvolver::pushInput(const float* in)
{
  std::copy(in, in + this->B, this->prepareInput());
  this->transformInput();
}

float* PartitionedConvolver::prepareInput()
{
  std::copy(this->Window.begin() + this->B, this->Window.end(), this->Window.begin());
  return this->Window.data() + this->B;
}

void PartitionedConvolver::transformInput()
{
  this->Head = (this->Head + this->P - 1) % this->P;
  this->Fft->forward(
    this->Window.data(), this->Fdl.data() + static_cast<std::size_t>(this->Head) * this->Stride);
}

void PartitionedConvolver::prefetch() const
{
  prefetchRange(this->Fdl.data(), this->Fdl.size() * sizeof(std::complex<float>));
  prefetchRange(this->Window.data(), this->Window.size() * sizeof(float));
}

void PartitionedConvolver::accumulate(const std::complex<float>* spectrum,
  std::complex<float>* acc) const
{
  this->updateSlots();
  spectral::multiplyAccumulate(this->Slots.data(),
    spectrum,
    static_cast<std::size_t>(this->Stride),
    this->P,
    this->bins(),
    acc);
}

void PartitionedConvolver::accumulate2(const std::complex<float>* spectrum1,
  const std::complex<float>* spectrum2,
  std::complex<float>* acc1,
  std::complex<float>* acc2) const
{
  this->updateSlots();
  spectral::multiplyAccumulate2(this->Slots.data(),
    spectrum1,
    spectrum2,
    static_cast<std::size_t>(this->Stride),
    this->P,
    this->bins(),
    acc1,
    acc2);
}

void PartitionedConvolver::finish(std::complex<float>* acc, float* out) const
{
  this->Fft->inverse(acc, this->Scratch.data());
  std::copy(this->Scratch.begin() + this->B, this->Scratch.end(), out);
}

void PartitionedConvolver::process(const float* in, float* out)
{
  this->pushInput(in);
  if (!this->HasFilter)
  {
    std::fill(out, out + this->B, 0.0f);
    return;
  }
  std::fill(this->Acc.begin(), this->Acc.end(), std::complex<float>(0.0f, 0.0f));
  this->accumulate(this->Current.data(), this->Acc.data());
  this->finish(this->Acc.data(), out);
  if (this->Fading)
  {
    std::fill(this->Acc2.begin(), this->Acc2.end(), std::complex<float>(0.0f, 0.0f));
    this->accumulate(this->Next.data(), this->Acc2.data());
    this->finish(this->Acc2.data(), this->Out2.data());
    for (int i = 0; i < this->B; ++i)
    {
      const float w = crossfadeIn(i, this->B);
      out[i] = (1.0f - w) * out[i] + w * this->Out2[static_cast<std::size_t>(i)];
    }
    std::swap(this->Current, this->Next);
    this->Fading = false;
  }
}
} // namespace parallax
