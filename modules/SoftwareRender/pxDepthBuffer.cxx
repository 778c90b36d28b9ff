// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxDepthBuffer.h"

#include "pxError.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace parallax
{
DepthBuffer::DepthBuffer(int width, int height, int bits, bool cleared)
  : Width(width)
  , Height(height)
  , Bits(bits)
{
  if (bits < 1 || bits > 32)
  {
    throw Error("depth buffer", "needs 1 to 32 bits (is " + std::to_string(bits) + ")");
  }
  if (width < 1 || height < 1)
  {
    throw Error("depth buffer", "needs a size of at least 1 x 1");
  }
  this->Values.reset(
    new std::uint32_t[static_cast<std::size_t>(width) * static_cast<std::size_t>(height)]);
  if (cleared)
  {
    this->clear();
  }
}

std::uint32_t DepthBuffer::farValue(int bits)
{
  return static_cast<std::uint32_t>((std::uint64_t{ 1 } << bits) - 1);
}

std::uint32_t DepthBuffer::quantize(double depth, int bits)
{
  if (std::isnan(depth))
  {
    return farValue(bits);
  }
  const double d = std::clamp(depth, 0.0, 1.0);
  const double levels = static_cast<double>(farValue(bits));
  return static_cast<std::uint32_t>(std::nearbyint(d * levels));
}

void DepthBuffer::clear(int rowBegin, int rowEnd)
{
  rowBegin = std::max(rowBegin, 0);
  rowEnd = std::min(rowEnd, this->Height);
  if (rowBegin >= rowEnd)
  {
    return;
  }
  std::fill(this->Values.get() + index(0, rowBegin),
    this->Values.get() + index(0, rowEnd),
    farValue(this->Bits));
}
} // namespace parallax
