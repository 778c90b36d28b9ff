// SPDX-License-Identifier: GPL-3.0-or-later
// ITD and ILD of the KEMAR set against the reference values (references.md section 4) and
// Woodworth's spherical-head model; the estimators on synthetic signals with known answers.
#include "pxAcousticsTestUtilities.h"

#include "pxHrtfAnalysis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using parallax::HrtfAnalysis;

namespace
{
// The horizontal-plane directions 0..180 degrees (the left half, SOFA azimuth).
std::vector<int> horizontalLeft(const parallax::HrtfSet& set)
{
  std::vector<int> idx;
  for (int i = 0; i < set.size(); ++i)
  {
    const auto& d = set.directions()[i];
    if (std::abs(d.Elevation) < 1e-3 && d.Azimuth >= -1e-3 && d.Azimuth <= 180 + 1e-3)
    {
      idx.push_back(i);
    }
  }
  return idx;
}
}

TEST(HrtfAnalysis, EstimatorsOnKnownDelays)
{
  // A band-limited pulse and a copy 13.4 samples later in the right ear: ITD = +13.4 / fs.
  const double fs = 48000;
  const int n = 1024;
  std::vector<float> l(n), r(n);
  auto pulse = [](double t) { return std::exp(-0.5 * t * t / 9.0) * std::cos(0.3 * t); };
  for (int i = 0; i < n; ++i)
  {
    l[i] = static_cast<float>(pulse(i - 200.0));
    r[i] = static_cast<float>(0.5 * pulse(i - 213.4));
  }
  EXPECT_NEAR(HrtfAnalysis::itdCrossCorrelation(l.data(), r.data(), n, fs) * fs, 13.4, 0.05);
  EXPECT_NEAR(HrtfAnalysis::itdOnset(l.data(), r.data(), n, fs) * fs, 13.4, 0.3);
  // Right ear 6 dB down: ILD +6 dB in every band the pulse has energy in.
  const auto ild = HrtfAnalysis::ildOctaveBands(l.data(), r.data(), n, fs, { 1000, 2000 });
  EXPECT_NEAR(ild[0], 20 * std::log10(2.0), 1e-3);
  EXPECT_NEAR(ild[1], 20 * std::log10(2.0), 1e-3);
}

TEST(HrtfAnalysis, Woodworth)
{
  // (a / c) (pi/2 + 1) with a = 8.75 cm, c = 343 m/s: 0.656 ms at 90 degrees.
  EXPECT_NEAR(HrtfAnalysis::woodworthItd(90, 0) * 1e3, 0.656, 5e-4);
  EXPECT_NEAR(HrtfAnalysis::woodworthItd(-90, 0) * 1e3, -0.656, 5e-4);
  EXPECT_NEAR(HrtfAnalysis::woodworthItd(0, 0), 0.0, 1e-15);
  EXPECT_NEAR(HrtfAnalysis::woodworthItd(30, 0), HrtfAnalysis::woodworthItd(150, 0), 1e-15);
}

TEST(HrtfAnalysis, KemarItd)
{
  PX_REQUIRE_KEMAR(0);
  const auto result = HrtfAnalysis::analyze(*kemarSet);
  const double xcorrMax = result.maxAbsItdCrossCorrelation() * 1e3;
  const double onsetMax = result.maxAbsItdOnset() * 1e3;
  RecordProperty("itd_max_xcorr_ms", std::to_string(xcorrMax));
  RecordProperty("itd_max_onset_ms", std::to_string(onsetMax));
  // The issue: maximum between 0.6 and 0.75 ms; references.md: 0.71 (xcorr), 0.63 (onset).
  EXPECT_GE(xcorrMax, 0.6);
  EXPECT_LE(xcorrMax, 0.75);
  EXPECT_NEAR(xcorrMax, 0.71, 0.02);
  EXPECT_GE(onsetMax, 0.6);
  EXPECT_LE(onsetMax, 0.75);
  EXPECT_NEAR(onsetMax, 0.63, 0.02);

  // RMS difference to Woodworth (a = 8.75 cm) over 0..180 degrees in the horizontal plane.
  double sumX = 0, sumO = 0;
  const auto idx = horizontalLeft(*kemarSet);
  ASSERT_EQ(idx.size(), 37u);
  for (int i : idx)
  {
    const auto& d = kemarSet->directions()[i];
    const double w = HrtfAnalysis::woodworthItd(d.Azimuth, d.Elevation);
    sumX += std::pow(result.ItdCrossCorrelation[i] - w, 2);
    sumO += std::pow(result.ItdOnset[i] - w, 2);
  }
  // Low-frequency ITDs are larger than Woodworth's (high-frequency) model: the 750 Hz
  // cross-correlation follows Kuhn's low-frequency limit 3 (a/c) sin(theta) instead.
  double sumK = 0;
  for (int i : idx)
  {
    const auto& d = kemarSet->directions()[i];
    const double k = 3 * 0.0875 / 343 * std::sin(d.Azimuth * 3.14159265358979 / 180);
    sumK += std::pow(result.ItdCrossCorrelation[i] - k, 2);
  }
  const double rmsKuhn = std::sqrt(sumK / idx.size()) * 1e3;
  const double rmsX = std::sqrt(sumX / idx.size()) * 1e3;
  const double rmsO = std::sqrt(sumO / idx.size()) * 1e3;
  RecordProperty("itd_rms_woodworth_xcorr_ms", std::to_string(rmsX));
  RecordProperty("itd_rms_woodworth_onset_ms", std::to_string(rmsO));
  std::cout << "ITD max xcorr " << xcorrMax << " ms, onset " << onsetMax << " ms; RMS to Woodworth "
            << rmsX << " / " << rmsO << " ms; xcorr to Kuhn " << rmsKuhn << " ms\n";
  EXPECT_LT(rmsO, 0.05);
  EXPECT_LT(rmsKuhn, 0.05);
  EXPECT_GT(rmsX, rmsO);

  // Signs: left (positive azimuth) arrives at the left ear first.
  const int left = kemarSet->nearest(90, 0), right = kemarSet->nearest(270, 0);
  EXPECT_GT(result.ItdCrossCorrelation[left], 0.5e-3);
  EXPECT_LT(result.ItdCrossCorrelation[right], -0.5e-3);
  EXPECT_GT(result.ItdOnset[left], 0.5e-3);
  EXPECT_LT(result.ItdOnset[right], -0.5e-3);
  EXPECT_NEAR(result.ItdCrossCorrelation[kemarSet->nearest(0, 0)], 0.0, 0.03e-3);
}

TEST(HrtfAnalysis, KemarIld)
{
  PX_REQUIRE_KEMAR(0);
  const auto result = HrtfAnalysis::analyze(*kemarSet);
  const auto& c = result.Centres;
  auto band = [&](double f)
  { return static_cast<std::size_t>(std::find(c.begin(), c.end(), f) - c.begin()); };
  const int front = kemarSet->nearest(0, 0), left = kemarSet->nearest(90, 0);
  for (std::size_t b = 0; b < c.size(); ++b)
  {
    // KEMAR is nearly symmetric: near 0 dB straight ahead.
    EXPECT_LT(std::abs(result.Ild[front][b]), 1.5) << c[b] << " Hz";
  }
  EXPECT_GT(result.Ild[left][band(8000)], result.Ild[left][band(1000)]);
  EXPECT_GT(result.Ild[left][band(1000)], 3.0);
  const int right = kemarSet->nearest(270, 0);
  EXPECT_LT(result.Ild[right][band(8000)], -10.0);

  // Octave-band maxima over all directions, references.md: 1 kHz 10.8, 2 kHz 17.6,
  // 8 kHz 25.6, 16 kHz 29.8 dB.
  const auto maxIld = result.maxAbsIld();
  std::cout << "max ILD:";
  for (std::size_t b = 0; b < c.size(); ++b)
  {
    std::cout << " " << c[b] << " Hz " << maxIld[b];
  }
  std::cout << "\n";
  // The reference maxima are those of the horizontal plane (all directions: 13.1 dB at 1 kHz
  // and 30.4 dB at 8 kHz, below the plane).
  std::vector<double> horizontal(c.size(), 0.0);
  for (std::size_t b = 0; b < c.size(); ++b)
  {
    for (int i : horizontalLeft(*kemarSet))
    {
      horizontal[b] = std::max(horizontal[b], std::abs(result.Ild[i][b]));
    }
    EXPECT_GE(maxIld[b], horizontal[b]);
  }
  EXPECT_NEAR(horizontal[band(1000)], 10.8, 0.3);
  EXPECT_NEAR(horizontal[band(2000)], 17.6, 0.3);
  EXPECT_NEAR(horizontal[band(8000)], 25.6, 0.3);
  EXPECT_NEAR(horizontal[band(16000)], 29.8, 0.3);
}
