// SPDX-License-Identifier: GPL-3.0-or-later
// Crosstalk cancellation at +-30 degrees on KEMAR: separation for the matched head (issue:
// >= 40 dB mean 400 Hz - 16 kHz with beta = 1e-3; references.md: about 60 dB, filter gain
// 23.6 dB), its drop for head rotation and shift, the seed's iterative series against the
// closed form, and a time-domain simulation through the processor.
#include "pxAcousticsTestUtilities.h"

#include "pxAlignedVector.h"
#include "pxCrosstalkCanceller.h"
#include "pxCrosstalkProcessor.h"
#include "pxError.h"
#include "pxFft.h"
#include "pxHrtfLookup.h"
#include "pxPartitionedConvolver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using parallax::CrosstalkCanceller;
using parallax::HrtfLookup;

namespace
{
CrosstalkCanceller::Geometry standard()
{
  CrosstalkCanceller::Geometry g;
  g.LeftAzimuth = 30;
  g.RightAzimuth = -30;
  return g;
}
}

TEST(Crosstalk, MatchedHeadSeparation)
{
  PX_REQUIRE_KEMAR(0);
  const HrtfLookup lookup(*kemarSet);
  CrosstalkCanceller::Settings s;
  s.Beta = 1e-3;
  const auto plant = CrosstalkCanceller::plant(lookup, standard(), kemarSet->taps());
  const auto f = CrosstalkCanceller::designClosedForm(plant, s);
  EXPECT_EQ(f.Taps, 4096);
  EXPECT_EQ(f.ModellingDelay, 2048);
  const auto sep = CrosstalkCanceller::separation(plant, f);
  std::cout << "matched head: separation mean " << sep.MeanDb << " dB, min " << sep.MinDb
            << " dB, filter gain " << f.GainDb << " dB\n";
  RecordProperty("separation_db_mean", std::to_string(sep.MeanDb));
  EXPECT_GE(sep.MeanDb, 40.0);
  // references.md: "about 60 dB"; this implementation gives 68 dB (mean of the dB values of
  // both ears over the FFT bins of 400 Hz - 16 kHz, at the file's 44.1 kHz).
  EXPECT_NEAR(sep.MeanDb, 64.0, 8.0);
  EXPECT_NEAR(f.GainDb, 23.6, 1.5);
  // A stronger regularisation buys filter gain with separation.
  s.Beta = 1e-1;
  const auto g = CrosstalkCanceller::designClosedForm(plant, s);
  EXPECT_LT(g.GainDb, f.GainDb);
  EXPECT_LT(CrosstalkCanceller::separation(plant, g).MeanDb, sep.MeanDb);
}

TEST(Crosstalk, HeadRotationAndShiftDegradeSeparation)
{
  PX_REQUIRE_KEMAR(0);
  const HrtfLookup lookup(*kemarSet);
  CrosstalkCanceller::Settings s;
  const auto plant = CrosstalkCanceller::plant(lookup, standard(), kemarSet->taps());
  const auto f = CrosstalkCanceller::designClosedForm(plant, s);
  auto yawed = standard();
  yawed.HeadYaw = 5;
  auto shifted = standard();
  shifted.ShiftLeft = 0.01;
  const int n = kemarSet->taps() + 16;
  const double matched = CrosstalkCanceller::separation(plant, f).MeanDb;
  const double yaw =
    CrosstalkCanceller::separation(CrosstalkCanceller::plant(lookup, yawed, n), f).MeanDb;
  const double shift =
    CrosstalkCanceller::separation(CrosstalkCanceller::plant(lookup, shifted, n), f).MeanDb;
  std::cout << "separation: matched " << matched << " dB, yaw 5 deg " << yaw << " dB, shift 1 cm "
            << shift << " dB\n";
  // references.md: 18.6 dB for 5 degrees of yaw, 10.3 dB for 1 cm of lateral shift.
  EXPECT_NEAR(yaw, 18.6, 4.0);
  EXPECT_NEAR(shift, 10.3, 4.0);
  EXPECT_LT(yaw, matched - 20);
}

TEST(Crosstalk, IterativeSeriesEqualsClosedFormWhereItConverges)
{
  PX_REQUIRE_KEMAR(0);
  const HrtfLookup lookup(*kemarSet);
  const auto plant = CrosstalkCanceller::plant(lookup, standard(), kemarSet->taps());
  CrosstalkCanceller::Settings s;
  s.Beta = 0; // the series sums to the unregularised inverse
  const auto iterative = CrosstalkCanceller::designIterative(plant, s);
  const auto exact = CrosstalkCanceller::designClosedForm(plant, s);
  const double fraction = double(iterative.DivergentBins) / iterative.Bins;
  std::cout << "iterative: " << iterative.DivergentBins << " of " << iterative.Bins
            << " bins with |K| >= 1 (" << 100 * fraction << " %), " << iterative.UnconvergedBins
            << " not converged\n";
  // references.md: the series diverges in 0.4-1.5 % of the bins.
  EXPECT_GT(iterative.DivergentBins, 0);
  EXPECT_LT(fraction, 0.05);

  // Compare per bin where |K| < 1 (recomputed here from the plant's spectra).
  const int n = 4096;
  parallax::RealFft fft(n);
  parallax::AlignedFloats buf(n);
  auto spectrum = [&](const std::vector<float>& x)
  {
    std::fill(buf.begin(), buf.end(), 0.0f);
    std::copy(x.begin(), x.end(), buf.begin());
    parallax::AlignedComplex out(static_cast<std::size_t>(fft.bins()));
    fft.forward(buf.data(), out.data());
    return out;
  };
  const auto oll = spectrum(plant.Ir[0][0]), olr = spectrum(plant.Ir[0][1]);
  const auto orl = spectrum(plant.Ir[1][0]), orr = spectrum(plant.Ir[1][1]);
  int compared = 0;
  double worst = 0;
  for (int i = 0; i < 2; ++i)
  {
    for (int j = 0; j < 2; ++j)
    {
      const auto a = spectrum(iterative.C[i][j]), b = spectrum(exact.C[i][j]);
      for (int k = 1; k < fft.bins(); ++k)
      {
        const std::complex<double> kk =
          std::complex<double>(olr[k]) * std::complex<double>(orl[k]) /
          (std::complex<double>(oll[k]) * std::complex<double>(orr[k]));
        if (std::abs(kk) < 0.9)
        {
          worst = std::max(worst, double(std::abs(a[k] - b[k]) / std::max(std::abs(b[k]), 1e-6f)));
          ++compared;
        }
      }
    }
  }
  EXPECT_GT(compared, 4 * 1800);
  EXPECT_LT(worst, 1e-3);
}

TEST(Crosstalk, TimeDomainSimulationThroughTheProcessor)
{
  PX_REQUIRE_KEMAR(0);
  const HrtfLookup lookup(*kemarSet);
  const auto plant = CrosstalkCanceller::plant(lookup, standard(), kemarSet->taps());
  const auto f = CrosstalkCanceller::designClosedForm(plant, CrosstalkCanceller::Settings());
  // Noise meant for the left ear only, through the CTC filters and the plant.
  const int block = 128, blocks = 400;
  parallax::CrosstalkProcessor ctc(block, f.Taps);
  ctc.setFilters(f);
  parallax::PartitionedConvolver h[2][2] = { { { block, kemarSet->taps() },
                                               { block, kemarSet->taps() } },
    { { block, kemarSet->taps() }, { block, kemarSet->taps() } } };
  for (int e = 0; e < 2; ++e)
  {
    for (int sp = 0; sp < 2; ++sp)
    {
      h[e][sp].setFilter(plant.Ir[e][sp].data(), static_cast<int>(plant.Ir[e][sp].size()));
    }
  }
  std::mt19937 rng(3);
  std::normal_distribution<float> g(0.0f, 0.1f);
  std::vector<float> xl(block), xr(block, 0.0f), yl(block), yr(block), t(block);
  std::vector<float> earL, earR;
  for (int b = 0; b < blocks; ++b)
  {
    for (auto& v : xl)
    {
      v = g(rng);
    }
    ctc.process(xl.data(), xr.data(), yl.data(), yr.data());
    std::vector<float> el(block, 0.0f), er(block, 0.0f);
    const float* feed[2] = { yl.data(), yr.data() };
    for (int e = 0; e < 2; ++e)
    {
      for (int sp = 0; sp < 2; ++sp)
      {
        h[e][sp].process(feed[sp], t.data());
        for (int i = 0; i < block; ++i)
        {
          (e == 0 ? el : er)[i] += t[i];
        }
      }
    }
    earL.insert(earL.end(), el.begin(), el.end());
    earR.insert(earR.end(), er.begin(), er.end());
  }
  // After the filters have filled (4096 taps), the right ear hears far less than the left.
  double pl = 0, pr = 0;
  for (std::size_t i = 8192; i < earL.size(); ++i)
  {
    pl += earL[i] * earL[i];
    pr += earR[i] * earR[i];
  }
  const double separation = 10 * std::log10(pl / pr);
  std::cout << "time-domain broadband separation: " << separation << " dB\n";
  EXPECT_GT(separation, 25.0);
}

TEST(Crosstalk, BadSettingsAreErrors)
{
  CrosstalkCanceller::Plant p;
  EXPECT_THROW(CrosstalkCanceller::designClosedForm(p, {}), parallax::Error);
  p.SampleRate = 48000;
  for (auto& row : p.Ir)
  {
    for (auto& ir : row)
    {
      ir.assign(16, 0.1f);
    }
  }
  CrosstalkCanceller::Settings s;
  s.Taps = 1000;
  EXPECT_THROW(CrosstalkCanceller::designClosedForm(p, s), parallax::Error);
  s.Taps = 1024;
  s.Beta = -1;
  EXPECT_THROW(CrosstalkCanceller::designClosedForm(p, s), parallax::Error);
}

TEST(Crosstalk, ProcessorCrossfadesFilterUpdates)
{
  // Two random filter sets; switching at block 5 blends the outputs over that block.
  std::mt19937 rng(9);
  std::normal_distribution<float> g(0.0f, 0.1f);
  auto randomFilters = [&]()
  {
    CrosstalkCanceller::Filters f;
    f.SampleRate = 48000;
    f.Taps = 256;
    for (auto& row : f.C)
    {
      for (auto& c : row)
      {
        c.resize(256);
        for (auto& v : c)
        {
          v = g(rng);
        }
      }
    }
    return f;
  };
  const auto f1 = randomFilters(), f2 = randomFilters();
  const int block = 64, blocks = 10;
  std::vector<float> xl(block * blocks), xr(block * blocks);
  for (int i = 0; i < block * blocks; ++i)
  {
    xl[i] = g(rng);
    xr[i] = g(rng);
  }
  auto run = [&](const CrosstalkCanceller::Filters* second)
  {
    parallax::CrosstalkProcessor p(block, 256);
    p.setFilters(f1);
    std::vector<float> yl(block * blocks), yr(block * blocks);
    for (int b = 0; b < blocks; ++b)
    {
      if (second && b == 5)
      {
        p.setFilters(*second);
      }
      p.process(
        xl.data() + b * block, xr.data() + b * block, yl.data() + b * block, yr.data() + b * block);
    }
    return std::make_pair(yl, yr);
  };
  const auto a = run(nullptr), b = run(&f2);
  parallax::CrosstalkProcessor only2(block, 256);
  only2.setFilters(f2);
  std::vector<float> cl(block * blocks), cr(block * blocks);
  for (int k = 0; k < blocks; ++k)
  {
    only2.process(
      xl.data() + k * block, xr.data() + k * block, cl.data() + k * block, cr.data() + k * block);
  }
  for (int i = 0; i < block * blocks; ++i)
  {
    const int k = i / block;
    const double w = k < 5 ? 0.0 : k > 5 ? 1.0 : parallax::crossfadeIn(i - 5 * block, block);
    ASSERT_NEAR(b.first[i], (1 - w) * a.first[i] + w * cl[i], 1e-4) << i;
    ASSERT_NEAR(b.second[i], (1 - w) * a.second[i] + w * cr[i], 1e-4) << i;
  }
}
