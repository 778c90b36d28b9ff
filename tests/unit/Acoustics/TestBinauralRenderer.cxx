// SPDX-License-Identifier: GPL-3.0-or-later
// Binaural rendering: rendered noise carries the direction's ITD and ILD, distance gives
// 1/r and r/c, and a source circling the head gives no discontinuity (a hard filter switch
// does, so the measure can fail).
#include "pxAcousticsTestUtilities.h"

#include "pxBinauralRenderer.h"
#include "pxHrtfAnalysis.h"
#include "pxHrtfLookup.h"
#include "pxPartitionedConvolver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using parallax::BinauralRenderer;
using parallax::HrtfAnalysis;
using parallax::HrtfLookup;
using parallax::Vec3;

namespace
{
constexpr double Pi = 3.14159265358979323846;

// World position of SOFA azimuth/elevation at distance r for the identity head pose
// (x right, y up, -z forward).
Vec3 at(double az, double el, double r)
{
  const double a = az * Pi / 180, e = el * Pi / 180;
  return { -r * std::cos(e) * std::sin(a), r * std::sin(e), -r * std::cos(e) * std::cos(a) };
}

struct Ears
{
  std::vector<float> L, R;
};

Ears render(BinauralRenderer& r,
  const std::vector<float>& x,
  const std::function<void(int block)>& move = {})
{
  const int b = r.blockSize();
  Ears e;
  e.L.resize(x.size());
  e.R.resize(x.size());
  for (std::size_t i = 0; i + b <= x.size(); i += b)
  {
    if (move)
    {
      move(static_cast<int>(i / b));
    }
    const float* in[1] = { x.data() + i };
    r.process(in, e.L.data() + i, e.R.data() + i);
  }
  return e;
}

std::vector<float> noise(int n)
{
  std::mt19937 rng(5);
  std::normal_distribution<float> g(0.0f, 0.3f);
  std::vector<float> x(static_cast<std::size_t>(n));
  for (auto& v : x)
  {
    v = g(rng);
  }
  return x;
}

double rms(const std::vector<float>& x, std::size_t from)
{
  double s = 0;
  for (std::size_t i = from; i < x.size(); ++i)
  {
    s += x[i] * x[i];
  }
  return std::sqrt(s / (x.size() - from));
}
}

TEST(BinauralRenderer, SourceDirectionConvention)
{
  const parallax::Transform head = parallax::Transform::identity();
  const auto d = parallax::SourceDirection::of(at(60, 20, 3), head.inverse());
  EXPECT_NEAR(d.Azimuth, 60, 1e-9);
  EXPECT_NEAR(d.Elevation, 20, 1e-9);
  EXPECT_NEAR(d.Distance, 3, 1e-9);
  // Turning the head 90 degrees to the left puts a source in front on the right.
  const auto turned = parallax::Transform::rotation(90, { 0, 1, 0 });
  const auto e = parallax::SourceDirection::of(at(0, 0, 2), turned.inverse());
  EXPECT_NEAR(e.Azimuth, -90, 1e-9);
}

TEST(BinauralRenderer, RenderedNoiseCarriesTheItdAndIld)
{
  PX_REQUIRE_KEMAR(48000);
  const HrtfLookup lookup(*kemarSet);
  for (double az : { 60.0, -60.0, 30.0, 120.0 })
  {
    BinauralRenderer::Settings s;
    BinauralRenderer r(lookup, s);
    r.addSource(at(az, 0, 2.0));
    const auto x = noise(48000);
    const Ears e = render(r, x);
    const int i = kemarSet->nearest(az, 0);
    const double expected = HrtfAnalysis::itdCrossCorrelation(
      kemarSet->ir(i, 0), kemarSet->ir(i, 1), kemarSet->taps(), 48000);
    // The same estimator on 1 s of rendered ear signals (after the 20 ms start-up).
    const int skip = 1000;
    const double got =
      HrtfAnalysis::itdCrossCorrelation(e.L.data() + skip, e.R.data() + skip, 48000 - skip, 48000);
    EXPECT_NEAR(got * 1e3, expected * 1e3, 0.02) << "azimuth " << az;
    EXPECT_EQ(got > 0, az > 0);
    const auto ild = HrtfAnalysis::ildOctaveBands(
      e.L.data() + skip, e.R.data() + skip, 48000 - skip, 48000, { 1000, 4000 });
    const auto ref = HrtfAnalysis::ildOctaveBands(
      kemarSet->ir(i, 0), kemarSet->ir(i, 1), kemarSet->taps(), 48000, { 1000, 4000 });
    EXPECT_NEAR(ild[0], ref[0], 1.0) << "azimuth " << az;
    EXPECT_NEAR(ild[1], ref[1], 1.0) << "azimuth " << az;
  }
}

TEST(BinauralRenderer, DistanceAttenuationAndPropagationDelay)
{
  PX_REQUIRE_KEMAR(48000);
  const HrtfLookup lookup(*kemarSet);
  BinauralRenderer::Settings s;
  BinauralRenderer near(lookup, s), far(lookup, s);
  near.addSource(at(45, 0, 2.0));
  far.addSource(at(45, 0, 4.0));
  const auto x = noise(24000);
  const Ears a = render(near, x), b = render(far, x);
  // 1/r: 6.02 dB.
  EXPECT_NEAR(20 * std::log10(rms(a.L, 2000) / rms(b.L, 2000)), 20 * std::log10(2.0), 0.1);
  // r/c: 2 m / 343 m/s at 48 kHz = 279.9 samples between the two renders.
  const double lag =
    HrtfAnalysis::itdCrossCorrelation(a.L.data(), b.L.data(), 24000, 48000, 4000, 0.01);
  EXPECT_NEAR(lag * 48000, 2.0 / 343 * 48000, 0.3);
}

TEST(BinauralRenderer, CirclingSourceHasNoDiscontinuity)
{
  PX_REQUIRE_KEMAR(48000);
  const HrtfLookup lookup(*kemarSet);
  BinauralRenderer::Settings s;
  BinauralRenderer r(lookup, s);
  r.addSource(at(0, 0, 1.5));
  // A 500 Hz tone circling the head once per second, 2 s.
  const int n = 96000;
  std::vector<float> x(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
  {
    x[i] = static_cast<float>(0.5 * std::sin(2 * Pi * 500 * i / 48000.0));
  }
  auto azimuthOf = [](int block) { return 360.0 * (block + 1) * 128 / 48000.0; };
  const Ears e =
    render(r, x, [&](int block) { r.setSourcePosition(0, at(azimuthOf(block), 0, 1.5)); });
  // 0.96 degrees per block: with the default 1-degree update angle every second block gets a
  // new (crossfaded) filter.
  EXPECT_GT(r.crossfades(), 300);
  EXPECT_LT(r.crossfades(), 500);

  // Discontinuity measure: the largest second difference relative to the signal's peak.
  // A clean 500 Hz tone has 4 sin^2(pi 500 / 48000) = 0.0043; a jump of 1 % of the peak adds 0.01.
  auto measure = [](const std::vector<float>& y)
  {
    double peak = 0, d2 = 0;
    for (std::size_t i = 4800; i < y.size(); ++i)
    {
      peak = std::max(peak, static_cast<double>(std::abs(y[i])));
      d2 = std::max(d2, static_cast<double>(std::abs(y[i] - 2 * y[i - 1] + y[i - 2])));
    }
    return d2 / peak;
  };
  const double smooth = std::max(measure(e.L), measure(e.R));
  std::cout << "circling source: max second difference / peak = " << smooth << "\n";
  const double threshold = 0.01;
  EXPECT_LT(smooth, threshold);

  // The same motion with hard switches between the nearest measured IRs exceeds it.
  parallax::PartitionedConvolver conv(128, kemarSet->taps());
  parallax::AlignedComplex spec(static_cast<std::size_t>(conv.spectrumSize()));
  parallax::AlignedComplex acc(static_cast<std::size_t>(conv.bins()));
  std::vector<float> hard(static_cast<std::size_t>(n));
  for (int b = 0; b * 128 < n; ++b)
  {
    const int i = kemarSet->nearest(azimuthOf(b), 0);
    conv.filterSpectrum(kemarSet->ir(i, 0), kemarSet->taps(), spec.data());
    conv.pushInput(x.data() + b * 128);
    std::fill(acc.begin(), acc.end(), std::complex<float>(0, 0));
    conv.accumulate(spec.data(), acc.data());
    conv.finish(acc.data(), hard.data() + b * 128);
  }
  const double switched = measure(hard);
  std::cout << "hard switching: " << switched << "\n";
  EXPECT_GT(switched, threshold);
}

TEST(BinauralRenderer, ManySourcesSumLinearly)
{
  PX_REQUIRE_KEMAR(48000);
  const HrtfLookup lookup(*kemarSet);
  BinauralRenderer::Settings s;
  BinauralRenderer both(lookup, s), a(lookup, s), b(lookup, s);
  both.addSource(at(20, 10, 2));
  both.addSource(at(-100, -20, 3));
  a.addSource(at(20, 10, 2));
  b.addSource(at(-100, -20, 3));
  const auto x1 = noise(4096);
  std::vector<float> x2(x1.rbegin(), x1.rend());
  std::vector<float> l(4096), r(4096), la(4096), ra(4096), lb(4096), rb(4096);
  for (int i = 0; i < 4096; i += 128)
  {
    const float* in[2] = { x1.data() + i, x2.data() + i };
    both.process(in, l.data() + i, r.data() + i);
    a.process(in, la.data() + i, ra.data() + i);
    b.process(in + 1, lb.data() + i, rb.data() + i);
  }
  for (int i = 0; i < 4096; ++i)
  {
    ASSERT_NEAR(l[i], la[i] + lb[i], 1e-5);
    ASSERT_NEAR(r[i], ra[i] + rb[i], 1e-5);
  }
}
