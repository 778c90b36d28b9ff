// SPDX-License-Identifier: GPL-3.0-or-later
// Direction lookup: exact at measured directions, delays interpolated separately (no comb
// filter between directions whose IRs have different delays), continuous weights.
#include "pxAcousticsTestUtilities.h"

#include "pxAlignedVector.h"
#include "pxFft.h"
#include "pxHrtfAnalysis.h"
#include "pxHrtfLookup.h"

#include <gtest/gtest.h>

#include <cmath>

using parallax::HrtfLookup;

namespace
{
// Magnitude in dB of x at the bins of a 4096-point FFT.
std::vector<double> magnitudeDb(const std::vector<float>& x)
{
  parallax::RealFft fft(4096);
  parallax::AlignedFloats buf(4096, 0.0f);
  parallax::AlignedComplex spec(static_cast<std::size_t>(fft.bins()));
  std::copy(x.begin(), x.end(), buf.begin());
  fft.forward(buf.data(), spec.data());
  std::vector<double> db;
  for (const auto& c : spec)
  {
    db.push_back(20 * std::log10(std::abs(c) + 1e-12));
  }
  return db;
}
}

TEST(HrtfLookup, ExactAtMeasuredDirections)
{
  PX_REQUIRE_KEMAR(48000);
  const HrtfLookup lookup(*kemarSet);
  for (int i : { 0, 100, 355, 709 })
  {
    const auto& d = kemarSet->directions()[i];
    const auto w = lookup.weights(d.Azimuth, d.Elevation);
    ASSERT_EQ(w.Count, 1);
    EXPECT_EQ(w.Index[0], i);
    const auto ir = lookup.response(d.Azimuth, d.Elevation, 1, kemarSet->taps());
    for (int k = 0; k < kemarSet->taps(); ++k)
    {
      ASSERT_EQ(ir[k], kemarSet->ir(i, 1)[k]);
    }
    // The aligned response with its delay put back (exact shift) is the measured IR again.
    const auto shifted = lookup.response(d.Azimuth, d.Elevation, 0, kemarSet->taps(), 0.0);
    EXPECT_EQ(shifted[40], kemarSet->ir(i, 0)[40]);
  }
}

TEST(HrtfLookup, WeightsAreContinuousAndNormalised)
{
  PX_REQUIRE_KEMAR(0);
  const HrtfLookup lookup(*kemarSet);
  // Along a path through many cells, the interpolated delay changes smoothly.
  double prevDelay = -1;
  double maxJump = 0;
  for (double az = 0; az <= 360; az += 0.05)
  {
    const auto w = lookup.weights(az, 7.0);
    double sum = 0, delay = 0;
    for (int s = 0; s < w.Count; ++s)
    {
      EXPECT_GE(w.Weight[s], 0.0f);
      sum += w.Weight[s];
      delay += w.Weight[s] * lookup.delay(w.Index[s], 0);
    }
    EXPECT_NEAR(sum, 1.0, 1e-5);
    if (prevDelay >= 0)
    {
      maxJump = std::max(maxJump, std::abs(delay - prevDelay));
    }
    prevDelay = delay;
  }
  // 0.05 degree steps; the left-ear delay spans about 30 samples over 180 degrees
  // (0.17 samples per degree): a jump of a whole neighbour would be several samples.
  EXPECT_LT(maxJump, 0.2);
}

TEST(HrtfLookup, InterpolationDoesNotCombFilter)
{
  PX_REQUIRE_KEMAR(48000);
  const HrtfLookup lookup(*kemarSet);
  // Half way between 80 and 85 degrees (horizontal plane), contralateral ear: the two IRs
  // arrive at different times, so averaging the raw IRs cancels where they are in opposite
  // phase (a comb filter).
  const int a = kemarSet->nearest(80, 0), b = kemarSet->nearest(85, 0);
  const int n = kemarSet->taps();
  std::vector<float> naive(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k)
  {
    naive[k] = 0.5f * (kemarSet->ir(a, 1)[k] + kemarSet->ir(b, 1)[k]);
  }
  const auto interp = lookup.response(82.5, 0, 1, n);
  const auto ma = magnitudeDb(std::vector<float>(kemarSet->ir(a, 1), kemarSet->ir(a, 1) + n));
  const auto mb = magnitudeDb(std::vector<float>(kemarSet->ir(b, 1), kemarSet->ir(b, 1) + n));
  const auto mn = magnitudeDb(naive);
  const auto mi = magnitudeDb(interp);
  // Worst drop below the quieter neighbour, 1..16 kHz.
  double naiveDrop = 0, interpDrop = 0;
  for (std::size_t k = 0; k < ma.size(); ++k)
  {
    const double f = k * 48000.0 / 4096;
    if (f < 1000 || f > 16000)
    {
      continue;
    }
    const double floor = std::min(ma[k], mb[k]);
    naiveDrop = std::max(naiveDrop, floor - mn[k]);
    interpDrop = std::max(interpDrop, floor - mi[k]);
  }
  std::cout << "largest drop below both neighbours: raw average " << naiveDrop
            << " dB, ITD-separated " << interpDrop << " dB\n";
  // Measured here: 37 dB for the raw average, 5.9 dB for minimum phase + separate delay.
  EXPECT_LT(interpDrop, 8.0);
  EXPECT_GT(naiveDrop, interpDrop + 20.0);
  // And the interpolated ITD lies between the neighbours'.
  const auto il = lookup.response(82.5, 0, 0, n);
  const double itd = parallax::HrtfAnalysis::itdOnset(il.data(), interp.data(), n, 48000);
  const double ia =
    parallax::HrtfAnalysis::itdOnset(kemarSet->ir(a, 0), kemarSet->ir(a, 1), n, 48000);
  const double ib =
    parallax::HrtfAnalysis::itdOnset(kemarSet->ir(b, 0), kemarSet->ir(b, 1), n, 48000);
  EXPECT_GE(itd, std::min(ia, ib) - 1.0 / 48000);
  EXPECT_LE(itd, std::max(ia, ib) + 1.0 / 48000);
}
