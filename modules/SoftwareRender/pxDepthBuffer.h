// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxDepthBuffer_h
#define pxDepthBuffer_h

#include "ParallaxSoftwareRenderModule.h"

#include <cstdint>
#include <memory>

namespace parallax
{
/**
 * Stage 6: the z-buffer (seed II.8) with a word length of `bits` (1 to 32; 16, 24 and 32 are
 * the usual ones, 24 the seed's "üblich"). Depth in [0, 1] (0 = near plane, 1 = far plane)
 * is stored as an integer of 2^bits levels, q = round(d * (2^bits - 1)), OpenGL's
 * fixed-point depth conversion; values outside [0, 1] are clamped.
 *
 * Tie rule (GL_LESS): a fragment passes only when it is strictly nearer, q < stored. Equal
 * quantised depths keep the fragment that was drawn FIRST. Two surfaces closer together than
 * one level (1 / (2^bits - 1) in window depth) therefore show the one drawn first, which is
 * why the renderer draws in a fixed order (node order, then cell order) and why coarse
 * buffers show it as z-fighting. The buffer clears to the far value 2^bits - 1, so nothing
 * lying exactly on the far plane is drawn.
 */
class PARALLAXSOFTWARERENDER_EXPORT DepthBuffer
{
public:
  /**
   * cleared = false leaves the values undefined until clear() (a FrameBuffer whose threads
   * each clear their own rows: the memory is first touched by the thread that uses it).
   */
  DepthBuffer(int width, int height, int bits, bool cleared = true);

  static std::uint32_t quantize(double depth, int bits);
  static std::uint32_t farValue(int bits);

  int width() const { return this->Width; }
  int height() const { return this->Height; }
  int bits() const { return this->Bits; }
  std::uint32_t quantize(double depth) const { return quantize(depth, this->Bits); }

  /** Set every value of rows [rowBegin, rowEnd) to the far value. */
  void clear(int rowBegin, int rowEnd);
  void clear() { this->clear(0, this->Height); }

  std::uint32_t at(int x, int y) const { return this->Values[index(x, y)]; }
  /** q < stored. */
  bool test(int x, int y, std::uint32_t q) const { return q < this->Values[index(x, y)]; }
  /** Store q unconditionally. */
  void store(int x, int y, std::uint32_t q) { this->Values[index(x, y)] = q; }
  /** If q < stored, store q and return true. */
  bool testAndSet(int x, int y, std::uint32_t q)
  {
    std::uint32_t& v = this->Values[index(x, y)];
    if (q < v)
    {
      v = q;
      return true;
    }
    return false;
  }

private:
  std::size_t index(int x, int y) const
  {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(this->Width) +
           static_cast<std::size_t>(x);
  }
  int Width;
  int Height;
  int Bits;
  std::unique_ptr<std::uint32_t[]> Values;
};
} // namespace parallax

#endif
