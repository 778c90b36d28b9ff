// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxFft.h"

#include "pxAlignedVector.h"
#include "pxError.h"

#include <fftw3.h>

#include <map>
#include <mutex>

namespace parallax
{
struct RealFft::Plans
{
  fftwf_plan Forward = nullptr;
  fftwf_plan Inverse = nullptr;
};

namespace
{
// FFTW's planner is not thread-safe; plans are made once per size under this lock and kept
// for the life of the process (they are tiny), execution with the new-array interface is.
std::mutex& plannerMutex()
{
  static std::mutex m;
  return m;
}
std::map<int, std::shared_ptr<RealFft::Plans>>& planCache()
{
  static auto* cache = new std::map<int, std::shared_ptr<RealFft::Plans>>();
  return *cache;
}
}

RealFft::RealFft(int size)
  : Size(size)
{
  if (size < 2 || size % 2 != 0)
  {
    throw Error("FFT", "size must be even and at least 2, got " + std::to_string(size));
  }
  std::lock_guard<std::mutex> lock(plannerMutex());
  auto& cache = planCache();
  auto it = cache.find(size);
  if (it != cache.end())
  {
    this->P = it->second;
    return;
  }
  auto plans = std::make_shared<Plans>();
  AlignedFloats real(static_cast<std::size_t>(size));
  AlignedComplex spectrum(static_cast<std::size_t>(size / 2 + 1));
  auto* c = reinterpret_cast<fftwf_complex*>(spectrum.data());
  // Measured plans for the small sizes of block processing (planning takes milliseconds),
  // estimated ones for the large sizes of filter design and analysis (measuring those would
  // take longer than using them).
  const unsigned flags = size <= 1024 ? FFTW_MEASURE : FFTW_ESTIMATE;
  plans->Forward = fftwf_plan_dft_r2c_1d(size, real.data(), c, flags);
  plans->Inverse = fftwf_plan_dft_c2r_1d(size, c, real.data(), flags);
  if (!plans->Forward || !plans->Inverse)
  {
    throw Error("FFT", "FFTW could not plan a transform of size " + std::to_string(size));
  }
  cache[size] = plans;
  this->P = plans;
}

RealFft::~RealFft() = default;

void RealFft::forward(const float* in, std::complex<float>* out) const
{
  fftwf_execute_dft_r2c(
    this->P->Forward, const_cast<float*>(in), reinterpret_cast<fftwf_complex*>(out));
}

void RealFft::inverse(std::complex<float>* in, float* out) const
{
  fftwf_execute_dft_c2r(this->P->Inverse, reinterpret_cast<fftwf_complex*>(in), out);
  const float scale = 1.0f / static_cast<float>(this->Size);
  for (int i = 0; i < this->Size; ++i)
  {
    out[i] *= scale;
  }
}
} // namespace parallax
