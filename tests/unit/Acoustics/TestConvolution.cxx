// SPDX-License-Identifier: GPL-3.0-or-later
// Uniformly partitioned overlap-save convolution against direct convolution, its crossfade,
// and the fractional delay line.
#include "pxDelayLine.h"
#include "pxError.h"
#include "pxPartitionedConvolver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using parallax::PartitionedConvolver;

namespace
{
std::vector<float> noise(int n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<float> g(0.0f, 1.0f);
  std::vector<float> x(static_cast<std::size_t>(n));
  for (auto& v : x)
  {
    v = g(rng);
  }
  return x;
}

std::vector<double> direct(const std::vector<float>& x, const std::vector<float>& h)
{
  std::vector<double> y(x.size(), 0.0);
  for (std::size_t n = 0; n < x.size(); ++n)
  {
    for (std::size_t k = 0; k < h.size() && k <= n; ++k)
    {
      y[n] += static_cast<double>(h[k]) * x[n - k];
    }
  }
  return y;
}
}

TEST(PartitionedConvolver, EqualsDirectConvolution)
{
  for (int block : { 32, 128 })
  {
    for (int taps : { 1, 100, 558, 1024 })
    {
      const auto h = noise(taps, 7);
      const auto x = noise(block * 24, 11);
      PartitionedConvolver conv(block, taps);
      conv.setFilter(h.data(), taps);
      std::vector<float> y(x.size());
      for (std::size_t b = 0; b < x.size(); b += block)
      {
        conv.process(x.data() + b, y.data() + b);
      }
      const auto ref = direct(x, h);
      double err = 0, peak = 0;
      for (std::size_t i = 0; i < y.size(); ++i)
      {
        err = std::max(err, std::abs(y[i] - ref[i]));
        peak = std::max(peak, std::abs(ref[i]));
      }
      // Float precision: the relative error of an FFT of size 2B grows like log2(2B) eps.
      EXPECT_LT(err / peak, 2e-6) << "block " << block << " taps " << taps;
    }
  }
}

TEST(PartitionedConvolver, CrossfadesToANewFilter)
{
  const int block = 64, taps = 200;
  const auto h1 = noise(taps, 1), h2 = noise(taps, 2);
  const auto x = noise(block * 12, 3);
  PartitionedConvolver conv(block, taps);
  conv.setFilter(h1.data(), taps);
  std::vector<float> y(x.size());
  for (int b = 0; b < 12; ++b)
  {
    if (b == 6)
    {
      conv.setFilter(h2.data(), taps);
    }
    conv.process(x.data() + b * block, y.data() + b * block);
  }
  const auto y1 = direct(x, h1), y2 = direct(x, h2);
  for (int i = 0; i < 12 * block; ++i)
  {
    const int b = i / block;
    const double w = b < 6 ? 0.0 : b > 6 ? 1.0 : parallax::crossfadeIn(i - 6 * block, block);
    EXPECT_NEAR(y[i], (1 - w) * y1[i] + w * y2[i], 2e-4) << i;
  }
  EXPECT_NEAR(parallax::crossfadeIn(0, 128) + parallax::crossfadeIn(127, 128), 1.0, 1e-6);
}

TEST(PartitionedConvolver, RejectsBadSizes)
{
  EXPECT_THROW(PartitionedConvolver(100, 10), parallax::Error);
  EXPECT_THROW(PartitionedConvolver(128, 0), parallax::Error);
  PartitionedConvolver conv(64, 100);
  std::vector<float> h(200);
  EXPECT_THROW(conv.setFilter(h.data(), 200), parallax::Error);
}

TEST(DelayLine, IntegerAndFractionalDelays)
{
  parallax::DelayLine line(1000);
  const int n = 64;
  std::vector<float> x(n * 20), y(n * 20);
  const double w = 2 * 3.14159265358979 * 0.02;
  for (std::size_t i = 0; i < x.size(); ++i)
  {
    x[i] = static_cast<float>(std::sin(w * i));
  }
  for (int b = 0; b < 20; ++b)
  {
    line.write(x.data() + b * n, n);
    line.read(y.data() + b * n, n, 37.25, 37.25);
  }
  for (std::size_t i = 100; i < x.size(); ++i)
  {
    // Third-order Lagrange on a sine at 0.02 fs: error well under 1e-4.
    EXPECT_NEAR(y[i], std::sin(w * (i - 37.25)), 1e-4);
  }
  // Integer delays are exact.
  parallax::DelayLine exact(100);
  std::vector<float> ramp(64), out(64);
  for (int i = 0; i < 64; ++i)
  {
    ramp[i] = static_cast<float>(i);
  }
  exact.write(ramp.data(), 64);
  exact.read(out.data(), 64, 5, 5);
  for (int i = 5; i < 64; ++i)
  {
    EXPECT_EQ(out[i], ramp[i - 5]);
  }
  EXPECT_THROW(parallax::DelayLine(1), parallax::Error);
}
