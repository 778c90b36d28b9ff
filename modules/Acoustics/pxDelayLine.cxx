// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxDelayLine.h"

#include "pxError.h"
#include "pxSpectralKernels.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace parallax
{
DelayLine::DelayLine(int maxDelaySamples)
{
  if (maxDelaySamples < 4 || maxDelaySamples > (1 << 26))
  {
    throw Error("delay line", "maximum delay must be 4 to 2^26 samples");
  }
  int size = 1;
  while (size < maxDelaySamples + 8 + 4096)
  {
    size *= 2;
  }
  // The ring and a mirror of its first MirrorSize samples behind its end, so that every
  // window of up to MirrorSize samples is contiguous (the vectorised read).
  this->Buffer.assign(static_cast<std::size_t>(size + MirrorSize), 0.0f);
  this->Mask = size - 1;
  this->MaxDelay = maxDelaySamples;
}

void DelayLine::clear()
{
  std::fill(this->Buffer.begin(), this->Buffer.end(), 0.0f);
  this->Written = 0;
}

void DelayLine::write(const float* in, int n)
{
  // At most two contiguous pieces (n is far below the ring's size when it matters).
  int done = 0;
  while (done < n)
  {
    const long long start = (this->Written + done) & this->Mask;
    const int piece = static_cast<int>(
      std::min<long long>(n - done, static_cast<long long>(this->Mask) + 1 - start));
    std::memcpy(
      this->Buffer.data() + start, in + done, static_cast<std::size_t>(piece) * sizeof(float));
    if (start < MirrorSize)
    {
      const long long mirrored = std::min<long long>(piece, MirrorSize - start);
      std::memcpy(this->Buffer.data() + (this->Mask + 1) + start,
        in + done,
        static_cast<std::size_t>(mirrored) * sizeof(float));
    }
    done += piece;
  }
  this->Written += n;
}

float DelayLine::tap(double position) const
{
  // Lagrange interpolation through x[m-1], x[m], x[m+1], x[m+2] at m + f.
  const double fl = std::floor(position);
  const long long m = static_cast<long long>(fl);
  const double f = position - fl;
  auto x = [&](long long k)
  { return k < 0 ? 0.0f : this->Buffer[static_cast<std::size_t>(k & this->Mask)]; };
  const double xm1 = x(m - 1), x0 = x(m), x1 = x(m + 1), x2 = x(m + 2);
  const double c0 = -f * (f - 1) * (f - 2) / 6.0;
  const double c1 = (f + 1) * (f - 1) * (f - 2) / 2.0;
  const double c2 = -(f + 1) * f * (f - 2) / 2.0;
  const double c3 = (f + 1) * f * (f - 1) / 6.0;
  return static_cast<float>(c0 * xm1 + c1 * x0 + c2 * x1 + c3 * x2);
}

bool DelayLine::readSegment(float* out, int n, double d0, double d1) const
{
  const double lo = minimumDelay(), hi = this->MaxDelay;
  if (!(d0 >= lo && d0 <= hi && d1 >= lo && d1 <= hi))
  {
    return false; // clamped somewhere in the block: the per-sample path
  }
  // The read positions first + i - d(i) are linear in i (the delay ramps linearly, and both
  // ends are inside the limits, so no sample is clamped): i + offset + slope i.
  const long long first = this->Written - n;
  const double slope = -(d1 - d0) / n;
  const double p0 = static_cast<double>(first) - d0 + slope;
  const double pLast = p0 + (n - 1) * (1.0 + slope);
  const double pMin = std::min(p0, pLast), pMax = std::max(p0, pLast);
  if (pMin < 2.0)
  {
    return false; // the start of the stream (samples before it are 0)
  }
  // The samples the four-point windows touch (and a spare at each end), contiguous in the
  // ring or running on into its mirror.
  const long long low = static_cast<long long>(std::floor(pMin)) - 2;
  const long long high = static_cast<long long>(std::floor(pMax)) + 3;
  if (high - low + 1 > MirrorSize)
  {
    return false; // a delay jump longer than the mirror within the block
  }
  const float* samples = this->Buffer.data() + (low & this->Mask);
  spectral::lagrangeRamp(samples, out, n, p0 - static_cast<double>(low), slope);
  return true;
}

float DelayLine::at(double delay) const
{
  const double d = std::clamp(delay, minimumDelay(), this->MaxDelay);
  return this->tap(static_cast<double>(this->Written - 1) - d);
}

void DelayLine::read(float* out, int n, double d0, double d1) const
{
  if (n > 4096)
  {
    throw Error("delay line", "blocks of at most 4096 samples");
  }
  const long long first = this->Written - n;
  const float* buffer = this->Buffer.data();
  const long long size = static_cast<long long>(this->Mask) + 1;
  if (n > 0 && spectral::vectorised() && this->readSegment(out, n, d0, d1))
  {
    return;
  }
  for (int i = 0; i < n; ++i)
  {
    const double d = std::clamp(d0 + (d1 - d0) * (i + 1) / n, minimumDelay(), this->MaxDelay);
    const double position = static_cast<double>(first + i) - d;
    if (position < 1.0)
    {
      out[i] = this->tap(position); // the start of the stream: samples before it are 0
      continue;
    }
    // The same third-order Lagrange interpolation as tap(), in float, reading the four
    // neighbours straight from the ring unless they wrap around its end.
    const long long m = static_cast<long long>(position);
    const float f = static_cast<float>(position - static_cast<double>(m));
    const long long j = (m - 1) & this->Mask;
    float xm1, x0, x1, x2;
    if (j + 3 < size)
    {
      const float* q = buffer + j;
      xm1 = q[0];
      x0 = q[1];
      x1 = q[2];
      x2 = q[3];
    }
    else
    {
      xm1 = buffer[(m - 1) & this->Mask];
      x0 = buffer[m & this->Mask];
      x1 = buffer[(m + 1) & this->Mask];
      x2 = buffer[(m + 2) & this->Mask];
    }
    const float fp1 = f + 1.0f, fm1 = f - 1.0f, fm2 = f - 2.0f;
    out[i] = -f * fm1 * fm2 * (1.0f / 6.0f) * xm1 + fp1 * fm1 * fm2 * 0.5f * x0 -
             fp1 * f * fm2 * 0.5f * x1 + fp1 * f * fm1 * (1.0f / 6.0f) * x2;
  }
}
} // namespace parallax
