// SPDX-License-Identifier: GPL-3.0-or-later
// Acoustics timings (Google Benchmark), one core, 48 kHz, 128-sample blocks:
// (The rate and block are those of the target: 128 / 48000 = 2.667 ms per block; the
// KEMAR set is resampled from 44.1 to 48 kHz.)
// - BM_Binaural/N: N sources all moving every block (new delays and gains every block, a new
//   crossfaded HRTF when a source moved more than 1 degree), the real-time factor is the
//   block's 2.667 ms over the time per block; BM_BinauralEveryBlock/N: a new HRTF every block;
// - BM_BinauralStatic/N: the same sources standing still;
// - BM_PeerDirectFir/N: the textbook peer: N sources convolved with their (static) 558-tap
//   HRIRs by a direct FIR per ear, no interpolation, no crossfade;
// - BM_PeerPerSourceIfft/N: our convolver without the shared accumulators (one inverse FFT per
//   source and ear, two while crossfading), i.e. what a naive UPOLS renderer does;
// - BM_CtcDesign: the closed-form 2x2 regularised inversion, 4096 taps (plant given);
//   BM_CtcPlantAndDesign also looks the plant up for a tracked head;
// - BM_StaticPair10s: 10 s through one static HRIR pair (peer: scipy's oaconvolve);
// - BM_CtcProcess: one block through the 4 CTC filters (4096 taps), with a filter update
//   (crossfade) every block; BM_CtcTrackedBlock: plant, design and processing per block for a
//   moving head (TrackedCrosstalk).
#include "pxBinauralRenderer.h"
#include "pxCrosstalkCanceller.h"
#include "pxCrosstalkProcessor.h"
#include "pxHrtfLookup.h"
#include "pxHrtfSet.h"
#include "pxPartitionedConvolver.h"
#include "pxSpectralKernels.h"
#include "pxTrackedCrosstalk.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>

namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr int Block = 128;
constexpr double Rate = 48000;

const parallax::HrtfLookup& lookup()
{
  static const parallax::HrtfSet set = parallax::HrtfSet::load(PARALLAX_KEMAR_SOFA, Rate);
  static const parallax::HrtfLookup l(set);
  return l;
}

std::vector<std::vector<float>> noise(int sources)
{
  std::mt19937 rng(1);
  std::normal_distribution<float> g(0.0f, 0.1f);
  std::vector<std::vector<float>> x(static_cast<std::size_t>(sources), std::vector<float>(Block));
  for (auto& s : x)
  {
    for (auto& v : s)
    {
      v = g(rng);
    }
  }
  return x;
}

parallax::Vec3 orbit(int source, long long block)
{
  // Each source circles the head at its own radius, height and speed (1 turn in 1..4 s).
  const double t = block * Block / Rate;
  const double speed = 2 * Pi / (1.0 + (source % 7) * 0.5);
  const double a = speed * t + source;
  const double r = 1.0 + (source % 5);
  return { r * std::sin(a), 0.3 * std::sin(0.7 * a + source), -r * std::cos(a) };
}

void report(benchmark::State& state, int sources)
{
  const double blockSeconds = Block / Rate;
  state.counters["rt_factor"] =
    benchmark::Counter(blockSeconds * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["sources_rt"] =
    benchmark::Counter(blockSeconds * sources * state.iterations(), benchmark::Counter::kIsRate);
}

// N sources circling the head (moving: every block new positions, so new delays and gains,
// and a new crossfaded HRTF whenever a source moved by more than the 1-degree update angle;
// updateDeg 0: every block) or standing still (the steady-state cost). portable: the portable
// kernels (no AVX2) and the full-length responses, i.e. the code path before the 2026-12-12 20:30
// change.
void binaural(benchmark::State& state,
  bool moving,
  double updateDeg = 1.0,
  bool portable = false,
  bool fullLength = false)
{
  const int n = static_cast<int>(state.range(0));
  parallax::BinauralRenderer::Settings s;
  s.BlockSize = Block;
  s.FilterUpdateDeg = updateDeg;
  if (portable || fullLength)
  {
    s.MaximumTailDb = -std::numeric_limits<double>::infinity();
  }
  const bool previous = parallax::spectral::setVectorised(!portable);
  parallax::BinauralRenderer r(lookup(), s);
  for (int i = 0; i < n; ++i)
  {
    r.addSource(orbit(i, 0));
  }
  const auto x = noise(n);
  std::vector<const float*> in;
  for (const auto& v : x)
  {
    in.push_back(v.data());
  }
  std::vector<float> l(Block), rr(Block);
  long long block = 0;
  for (auto _ : state)
  {
    ++block;
    for (int i = 0; moving && i < n; ++i)
    {
      r.setSourcePosition(i, orbit(i, block));
    }
    r.process(in.data(), l.data(), rr.data());
    benchmark::DoNotOptimize(l.data());
  }
  parallax::spectral::setVectorised(previous);
  report(state, n);
  state.counters["crossfades_per_block"] =
    static_cast<double>(r.crossfades()) / std::max<long long>(block, 1);
}

void BM_Binaural(benchmark::State& state)
{
  binaural(state, true);
}
BENCHMARK(BM_Binaural)
  ->Arg(1)
  ->Arg(32)
  ->Arg(256)
  ->Arg(512)
  ->Arg(576)
  ->Arg(640)
  ->Arg(768)
  ->Arg(1024)
  ->Unit(benchmark::kMicrosecond);

// The same scene through the portable kernels and the full 528-tap responses: the renderer
// as it was before the AVX2 kernels were dispatched by hand and the responses truncated.
void BM_BinauralPortable(benchmark::State& state)
{
  binaural(state, true, 1.0, true, true);
}
BENCHMARK(BM_BinauralPortable)->Arg(32)->Arg(256)->Unit(benchmark::kMicrosecond);

// AVX2 kernels, full-length responses: the truncation's share.
void BM_BinauralFullLength(benchmark::State& state)
{
  binaural(state, true, 1.0, false, true);
}
BENCHMARK(BM_BinauralFullLength)->Arg(256)->Unit(benchmark::kMicrosecond);

// Every block a new filter for every source (the update angle off): the worst case.
void BM_BinauralEveryBlock(benchmark::State& state)
{
  binaural(state, true, 0.0);
}
BENCHMARK(BM_BinauralEveryBlock)->Arg(32)->Arg(256)->Unit(benchmark::kMicrosecond);

void BM_BinauralStatic(benchmark::State& state)
{
  binaural(state, false);
}
BENCHMARK(BM_BinauralStatic)->Arg(256)->Unit(benchmark::kMicrosecond);

void BM_PeerDirectFir(benchmark::State& state)
{
  const int n = static_cast<int>(state.range(0));
  const auto& lk = lookup();
  const int taps = lk.set().taps();
  const auto x = noise(n);
  // Per source: the HRIRs of a fixed direction and a history of taps samples.
  std::vector<std::vector<float>> history(
    static_cast<std::size_t>(n), std::vector<float>(taps + Block, 0.0f));
  std::vector<float> l(Block), r(Block);
  for (auto _ : state)
  {
    std::fill(l.begin(), l.end(), 0.0f);
    std::fill(r.begin(), r.end(), 0.0f);
    for (int s = 0; s < n; ++s)
    {
      auto& h = history[s];
      std::copy(h.begin() + Block, h.end(), h.begin());
      std::copy(x[s].begin(), x[s].end(), h.end() - Block);
      const int dir = (s * 37) % lk.size();
      const float* hl = lk.set().ir(dir, 0);
      const float* hr = lk.set().ir(dir, 1);
      for (int i = 0; i < Block; ++i)
      {
        const float* p = h.data() + taps + i; // newest sample of output i
        float al = 0, ar = 0;
        for (int k = 0; k < taps; ++k)
        {
          al += hl[k] * p[-k];
          ar += hr[k] * p[-k];
        }
        l[i] += al;
        r[i] += ar;
      }
    }
    benchmark::DoNotOptimize(l.data());
  }
  report(state, n);
}
BENCHMARK(BM_PeerDirectFir)->Arg(1)->Arg(32)->Unit(benchmark::kMicrosecond);

void BM_PeerPerSourceIfft(benchmark::State& state)
{
  const int n = static_cast<int>(state.range(0));
  const auto& lk = lookup();
  std::vector<std::unique_ptr<parallax::PartitionedConvolver>> conv;
  for (int i = 0; i < 2 * n; ++i)
  {
    conv.push_back(std::make_unique<parallax::PartitionedConvolver>(Block, lk.alignedTaps()));
  }
  const auto x = noise(n);
  std::vector<float> l(Block), r(Block), y(Block);
  std::vector<float> irl(static_cast<std::size_t>(lk.alignedTaps())), irr(irl.size());
  long long block = 0;
  for (auto _ : state)
  {
    ++block;
    std::fill(l.begin(), l.end(), 0.0f);
    std::fill(r.begin(), r.end(), 0.0f);
    for (int s = 0; s < n; ++s)
    {
      // A new interpolated filter per block (time domain, transformed by setFilter).
      const auto p = orbit(s, block);
      const double az = std::atan2(-p[0], -p[2]) * 180 / Pi;
      double dl = 0, dr = 0;
      lk.interpolate(az, 0, irl.data(), irr.data(), dl, dr);
      conv[2 * s]->setFilter(irl.data(), lk.alignedTaps());
      conv[2 * s + 1]->setFilter(irr.data(), lk.alignedTaps());
      conv[2 * s]->process(x[s].data(), y.data());
      for (int i = 0; i < Block; ++i)
      {
        l[i] += y[i];
      }
      conv[2 * s + 1]->process(x[s].data(), y.data());
      for (int i = 0; i < Block; ++i)
      {
        r[i] += y[i];
      }
    }
    benchmark::DoNotOptimize(l.data());
  }
  report(state, n);
}
BENCHMARK(BM_PeerPerSourceIfft)->Arg(1)->Arg(32)->Arg(256)->Unit(benchmark::kMicrosecond);

// 10 s of noise through a static 558-tap HRIR pair, block by block (the peer of scipy's
// offline oaconvolve in px_bench_acoustics_peer.py).
void BM_StaticPair10s(benchmark::State& state)
{
  const auto& set = lookup().set();
  const int dir = set.nearest(40, 0);
  parallax::PartitionedConvolver l(Block, set.taps()), r(Block, set.taps());
  l.setFilter(set.ir(dir, 0), set.taps());
  r.setFilter(set.ir(dir, 1), set.taps());
  const auto x = noise(1);
  std::vector<float> yl(Block), yr(Block);
  const int blocks = static_cast<int>(10 * Rate / Block);
  for (auto _ : state)
  {
    for (int b = 0; b < blocks; ++b)
    {
      l.process(x[0].data(), yl.data());
      r.process(x[0].data(), yr.data());
    }
    benchmark::DoNotOptimize(yl.data());
  }
  state.counters["rt_factor"] =
    benchmark::Counter(10.0 * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StaticPair10s)->Unit(benchmark::kMillisecond);

parallax::CrosstalkCanceller::Geometry geometry(double yaw)
{
  parallax::CrosstalkCanceller::Geometry g;
  g.HeadYaw = yaw;
  return g;
}

// CTC filter design per update: for a given plant, or with the plant looked up for a tracked
// head first (the head turning between -10 and 10 degrees).
void ctcDesign(benchmark::State& state, bool tracked)
{
  parallax::CrosstalkCanceller::Settings s;
  const auto fixed =
    parallax::CrosstalkCanceller::plant(lookup(), geometry(0), lookup().set().taps());
  parallax::CrosstalkCanceller::designClosedForm(fixed, s); // FFT plans
  double yaw = 0;
  for (auto _ : state)
  {
    yaw = yaw > 10 ? -10 : yaw + 0.37;
    const auto f = parallax::CrosstalkCanceller::designClosedForm(
      tracked ? parallax::CrosstalkCanceller::plant(lookup(), geometry(yaw), lookup().set().taps())
              : fixed,
      s);
    benchmark::DoNotOptimize(f.C[0][0].data());
  }
}

void BM_CtcDesign(benchmark::State& state)
{
  ctcDesign(state, false);
}
BENCHMARK(BM_CtcDesign)->Unit(benchmark::kMicrosecond);

void BM_CtcPlantAndDesign(benchmark::State& state)
{
  ctcDesign(state, true);
}
BENCHMARK(BM_CtcPlantAndDesign)->Unit(benchmark::kMicrosecond);

// TrackedCrosstalk per block along a moving head (yaw and a sideways shift change every
// block, so every block redesigns the filters and crossfades): the real cost of item 4.
// Arg 1: asynchronous (real-time output): the CPU time is the audio thread's (the callback
// path: post the head, swap finished filters in, process); the worker designs on the other core.
void BM_CtcTrackedBlock(benchmark::State& state)
{
  const parallax::Transform calibrated;
  parallax::TrackedCrosstalk::Settings ts;
  ts.Asynchronous = state.range(0) != 0;
  parallax::TrackedCrosstalk ctc(
    lookup(), geometry(0), calibrated, parallax::CrosstalkCanceller::Settings{}, ts, Block);
  const auto x = noise(2);
  std::vector<float> l(Block), r(Block);
  long long block = 0;
  for (auto _ : state)
  {
    ++block;
    const double t = block * Block / Rate;
    ctc.setHead(parallax::Transform::translation({ -0.02 * std::sin(t), 0, 0 }) *
                parallax::Transform::rotation(10 * std::sin(2 * t), { 0, 1, 0 }));
    ctc.process(x[0].data(), x[1].data(), l.data(), r.data());
    benchmark::DoNotOptimize(l.data());
  }
  report(state, 1);
  state.counters["designs_per_block"] =
    static_cast<double>(ctc.designs()) / std::max<long long>(block, 1);
  state.counters["swaps_per_block"] =
    static_cast<double>(ctc.swaps()) / std::max<long long>(block, 1);
}
BENCHMARK(BM_CtcTrackedBlock)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_CtcProcess(benchmark::State& state)
{
  const bool update = state.range(0) != 0;
  const auto plant =
    parallax::CrosstalkCanceller::plant(lookup(), geometry(0), lookup().set().taps());
  const auto f = parallax::CrosstalkCanceller::designClosedForm(plant, {});
  parallax::CrosstalkProcessor p(Block, f.Taps);
  p.setFilters(f);
  const auto x = noise(2);
  std::vector<float> l(Block), r(Block);
  for (auto _ : state)
  {
    if (update)
    {
      p.setFilters(f);
    }
    p.process(x[0].data(), x[1].data(), l.data(), r.data());
    benchmark::DoNotOptimize(l.data());
  }
  report(state, 1);
}
BENCHMARK(BM_CtcProcess)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
} // namespace

BENCHMARK_MAIN();
