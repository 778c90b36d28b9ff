// SPDX-License-Identifier: GPL-3.0-or-later
// Throughput of Parallax::Kinematics: rigid fits of 4-marker segments (segment-frames per
// second, both rotation methods, and the whole fitSegment loop over a MarkerTrial) and DLT
// triangulation (points per second, 2 and 4 views, and OpenCV's two-view triangulatePoints).
#include "pxDltCalibration.h"
#include "pxMarkerMatching.h"
#include "pxMarkerTracker.h"
#include "pxMarkerTrial.h"
#include "pxRigidFit.h"
#include "pxSegmentFitter.h"
#include "pxSyntheticRig.h"
#include "pxTriangulation.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace
{
using namespace parallax;

constexpr std::size_t Frames = 100000;

/** Local markers and Frames frames of noisy lab positions of a 4-marker cluster. */
struct FitData
{
  std::vector<double> X;
  std::vector<double> Y;
  FitData()
  {
    X = { 0, 0, 0, 100, 0, 0, 0, 80, 0, 20, 30, 60 };
    std::mt19937 rng(1);
    std::normal_distribution<double> noise(0.0, 0.5);
    Y.resize(Frames * 12);
    for (std::size_t f = 0; f < Frames; ++f)
    {
      const double a = 0.001 * static_cast<double>(f);
      const double c = std::cos(a);
      const double s = std::sin(a);
      for (int m = 0; m < 4; ++m)
      {
        const double* x = &X[3 * m];
        double* y = &Y[f * 12 + 3 * m];
        y[0] = c * x[0] - s * x[1] + 500 + noise(rng);
        y[1] = s * x[0] + c * x[1] - 200 + noise(rng);
        y[2] = x[2] + 950 + noise(rng);
      }
    }
  }
};

const FitData& fitData()
{
  static const FitData data;
  return data;
}

void fitLoop(benchmark::State& state, RigidFitMethod method)
{
  const FitData& d = fitData();
  RigidFitOptions options;
  options.Method = method;
  std::size_t f = 0;
  for (auto _ : state)
  {
    const RigidFit fit = fitRigid(d.X.data(), &d.Y[f * 12], nullptr, 4, options);
    benchmark::DoNotOptimize(fit.R[0]);
    f = (f + 1) % Frames;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.counters["segment_frames_per_s"] =
    benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_FitRigidFast(benchmark::State& state)
{
  fitLoop(state, RigidFitMethod::Fast);
}
void BM_FitRigidSvd(benchmark::State& state)
{
  fitLoop(state, RigidFitMethod::Svd);
}

/** The whole per-trial path: label lookup, float gather, fit, per-marker residuals. */
void BM_FitSegmentTrial(benchmark::State& state)
{
  const FitData& d = fitData();
  MarkerTrial trial;
  trial.Labels = { "A", "B", "C", "D" };
  trial.resize(Frames, 4);
  for (std::size_t i = 0; i < d.Y.size(); ++i)
  {
    trial.Positions[i] = static_cast<float>(d.Y[i]);
  }
  SegmentModel model;
  model.Definition.Name = "s";
  model.Definition.Markers = trial.Labels;
  model.Definition.Weights.assign(4, 1.0);
  for (int m = 0; m < 4; ++m)
  {
    model.Local.push_back({ d.X[3 * m], d.X[3 * m + 1], d.X[3 * m + 2] });
  }
  for (auto _ : state)
  {
    const SegmentTrajectory t = fitSegment(trial, model);
    benchmark::DoNotOptimize(t.Frames.back().R[0]);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * Frames));
  state.counters["segment_frames_per_s"] = benchmark::Counter(
    static_cast<double>(state.iterations() * Frames), benchmark::Counter::kIsRate);
}

struct TriangulationData
{
  std::vector<Camera> Cameras;
  std::vector<std::vector<ImageObservation>> Observations;
  TriangulationData()
  {
    Cameras = makeRingRig();
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> xy(-800.0, 800.0);
    std::uniform_real_distribution<double> z(100.0, 1900.0);
    unsigned seed = 1;
    while (Observations.size() < 10000)
    {
      auto obs = observePoint(Cameras, { xy(rng), xy(rng), z(rng) }, 0.5, ++seed);
      if (obs.size() == 4)
      {
        Observations.push_back(obs);
      }
    }
  }
};

const TriangulationData& triangulationData()
{
  static const TriangulationData data;
  return data;
}

void BM_TriangulateDlt(benchmark::State& state)
{
  const TriangulationData& d = triangulationData();
  const auto views = static_cast<std::size_t>(state.range(0));
  std::vector<std::vector<ImageObservation>> obs;
  for (const auto& o : d.Observations)
  {
    obs.emplace_back(o.begin(), o.begin() + static_cast<std::ptrdiff_t>(views));
  }
  std::size_t i = 0;
  for (auto _ : state)
  {
    const TriangulatedPoint p = triangulateDlt(d.Cameras, obs[i]);
    benchmark::DoNotOptimize(p.X[0]);
    i = (i + 1) % obs.size();
  }
  state.counters["points_per_s"] =
    benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_TriangulateOpenCv(benchmark::State& state)
{
  const TriangulationData& d = triangulationData();
  std::size_t i = 0;
  for (auto _ : state)
  {
    const auto& o = d.Observations[i];
    const TriangulatedPoint p = triangulateOpenCv(d.Cameras, o[0], o[1]);
    benchmark::DoNotOptimize(p.X[0]);
    i = (i + 1) % d.Observations.size();
  }
  state.counters["points_per_s"] =
    benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
/** 30 unlabelled markers seen by a 4-camera ring (0.3 px noise), blobs shuffled per camera. */
struct ReconstructionData
{
  std::vector<Camera> Cameras = makeRingRig();
  std::vector<std::vector<std::array<double, 2>>> Blobs;
  ReconstructionData()
  {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> xy(-700.0, 700.0);
    std::uniform_real_distribution<double> z(200.0, 1800.0);
    std::normal_distribution<double> noise(0.0, 0.3);
    this->Blobs.resize(this->Cameras.size());
    for (int p = 0; p < 30; ++p)
    {
      const std::array<double, 3> X{ xy(rng), xy(rng), z(rng) };
      for (std::size_t c = 0; c < this->Cameras.size(); ++c)
      {
        const auto uv = this->Cameras[c].project(X);
        this->Blobs[c].push_back({ uv[0] + noise(rng), uv[1] + noise(rng) });
      }
    }
    for (auto& b : this->Blobs)
    {
      std::shuffle(b.begin(), b.end(), rng);
    }
  }
};

void BM_ReconstructFrame(benchmark::State& state)
{
  static const ReconstructionData d;
  std::size_t points = 0;
  for (auto _ : state)
  {
    const auto found = reconstructMarkers(d.Cameras, d.Blobs);
    points += found.size();
    benchmark::DoNotOptimize(found.data());
  }
  state.counters["frames_per_s"] =
    benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["points_per_s"] =
    benchmark::Counter(static_cast<double>(points), benchmark::Counter::kIsRate);
}

/**
 * Tracking alone: 30 markers on circles (10 mm per frame, at least 60 mm apart) over 1000
 * frames, shuffled per frame, as reconstructMarkers would give them.
 */
void BM_TrackMarkers(benchmark::State& state)
{
  static const std::vector<std::vector<std::array<double, 3>>> points = []
  {
    std::vector<std::vector<std::array<double, 3>>> frames(1000);
    std::mt19937 rng(3);
    for (std::size_t f = 0; f < frames.size(); ++f)
    {
      for (int m = 0; m < 30; ++m)
      {
        const double a = 0.21 * m + 0.02 * static_cast<double>(f);
        const double r = 500.0 + 60.0 * (m % 5);
        frames[f].push_back({ r * std::cos(a), r * std::sin(a), 300.0 + 60.0 * m });
      }
      std::shuffle(frames[f].begin(), frames[f].end(), rng);
    }
    return frames;
  }();
  TrackingOptions options;
  std::size_t tracks = 0;
  for (auto _ : state)
  {
    const TrackingResult r = trackMarkers(points, options);
    tracks += r.Trial.markerCount();
    benchmark::DoNotOptimize(r.Trial.Positions.data());
  }
  state.counters["tracks"] = static_cast<double>(tracks) / static_cast<double>(state.iterations());
  state.counters["frames_per_s"] = benchmark::Counter(
    static_cast<double>(state.iterations() * points.size()), benchmark::Counter::kIsRate);
}

/** One camera's view of a 48-point 3-D calibration lattice (0.3 px noise). */
CalibrationView calibrationView()
{
  RingRigOptions options;
  options.Distortion.clear();
  const Camera cam = makeRingRig(options)[0];
  std::mt19937 rng(4);
  std::normal_distribution<double> noise(0.0, 0.3);
  CalibrationView v;
  v.Camera = cam.Name;
  v.Width = cam.Width;
  v.Height = cam.Height;
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      for (int k = 0; k < 3; ++k)
      {
        const std::array<double, 3> X{ -600.0 + 400.0 * i, -600.0 + 400.0 * j, 600.0 + 400.0 * k };
        const auto uv = cam.project(X);
        v.World.push_back(X);
        v.Pixels.push_back({ uv[0] + noise(rng), uv[1] + noise(rng) });
      }
    }
  }
  return v;
}

void BM_CalibrateDlt(benchmark::State& state)
{
  static const CalibrationView v = calibrationView();
  for (auto _ : state)
  {
    const DltCalibrationResult r = calibrateDlt(v);
    benchmark::DoNotOptimize(r.Rms);
  }
  state.counters["cameras_per_s"] =
    benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

/** The peer: OpenCV's calibrateCamera (no distortion terms, intrinsic guess) on the same view. */
void BM_CalibrateOpenCv(benchmark::State& state)
{
  static const CalibrationView v = calibrationView();
  static const Camera guess = calibrateDlt(v).Camera;
  for (auto _ : state)
  {
    const DltCalibrationResult r = refineCalibration(v, guess, false);
    benchmark::DoNotOptimize(r.Rms);
  }
  state.counters["cameras_per_s"] =
    benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
} // namespace

BENCHMARK(BM_ReconstructFrame)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TrackMarkers)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CalibrateDlt)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CalibrateOpenCv)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FitRigidFast);
BENCHMARK(BM_FitRigidSvd);
BENCHMARK(BM_FitSegmentTrial)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TriangulateDlt)->Arg(2)->Arg(4);
BENCHMARK(BM_TriangulateOpenCv);
BENCHMARK_MAIN();
