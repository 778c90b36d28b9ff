// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxAlignedVector_h
#define pxAlignedVector_h

#include <complex>
#include <cstdlib>
#include <new>
#include <vector>

namespace parallax
{
/** A std::allocator with 64-byte alignment, so SIMD FFT kernels can run on any buffer. */
template<typename T>
struct AlignedAllocator
{
  using value_type = T;
  AlignedAllocator() = default;
  template<typename U>
  AlignedAllocator(const AlignedAllocator<U>&) noexcept
  {
  }
  T* allocate(std::size_t n)
  {
    const std::size_t bytes = ((n * sizeof(T) + 63) / 64) * 64;
    void* p = std::aligned_alloc(64, bytes == 0 ? 64 : bytes);
    if (!p)
    {
      throw std::bad_alloc();
    }
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t) noexcept { std::free(p); }
  template<typename U>
  bool operator==(const AlignedAllocator<U>&) const noexcept
  {
    return true;
  }
  template<typename U>
  bool operator!=(const AlignedAllocator<U>&) const noexcept
  {
    return false;
  }
};

using AlignedFloats = std::vector<float, AlignedAllocator<float>>;
using AlignedComplex = std::vector<std::complex<float>, AlignedAllocator<std::complex<float>>>;
} // namespace parallax

#endif
