// SPDX-License-Identifier: GPL-3.0-or-later
// Crosstalk cancellation for a tracked head: the head's yaw and shift relative to the
// calibration, the filters redesigned along a moving head keep >= 40 dB of channel separation
// (400 Hz - 16 kHz, against the plant of the head where it is), without tracking the
// separation drops; and in the time domain, loudspeaker feeds rendered block by block along
// the movement and heard at the end pose keep the separation only when tracked.
#include "pxAcousticsTestUtilities.h"

#include "pxCrosstalkCanceller.h"
#include "pxHrtfLookup.h"
#include "pxPartitionedConvolver.h"
#include "pxTrackedCrosstalk.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using parallax::CrosstalkCanceller;
using parallax::TrackedCrosstalk;
using parallax::Transform;

namespace
{
const Transform calibrated = Transform::translation({ 0, 1.6, 0 });

// The head along the test movement: over 1 s it turns 12 degrees left and moves 3 cm left and
// 2 cm forward, then stays.
Transform headAt(double t)
{
  const double w = std::clamp(t, 0.0, 1.0);
  return calibrated * Transform::translation({ -0.03 * w, 0, -0.02 * w }) *
         Transform::rotation(12 * w, { 0, 1, 0 });
}

CrosstalkCanceller::Geometry standard()
{
  CrosstalkCanceller::Geometry g;
  g.LeftAzimuth = 30;
  g.RightAzimuth = -30;
  g.Distance = 2.0;
  return g;
}
}

TEST(TrackedCrosstalk, HeadGeometryRelativeToTheCalibration)
{
  const auto g = TrackedCrosstalk::geometryFor(standard(),
    calibrated,
    calibrated * Transform::translation({ -0.03, 0.01, -0.05 }) *
      Transform::rotation(10, { 0, 1, 0 }));
  EXPECT_NEAR(g.HeadYaw, 10.0, 1e-9);
  EXPECT_NEAR(g.ShiftLeft, 0.03, 1e-12);
  EXPECT_NEAR(g.ShiftFront, 0.05, 1e-12);
  EXPECT_EQ(g.LeftAzimuth, 30);
  // A calibration that was itself turned: only the relative pose counts.
  const Transform turned =
    Transform::translation({ 1, 1.6, 2 }) * Transform::rotation(-90, { 0, 1, 0 });
  const auto h = TrackedCrosstalk::geometryFor(
    standard(), turned, turned * Transform::rotation(-5, { 0, 1, 0 }));
  EXPECT_NEAR(h.HeadYaw, -5.0, 1e-9);
  EXPECT_NEAR(h.ShiftLeft, 0.0, 1e-12);
}

TEST(TrackedCrosstalk, SeparationAlongAMovingHead)
{
  PX_REQUIRE_KEMAR(0);
  const parallax::HrtfLookup lookup(*kemarSet);
  CrosstalkCanceller::Settings design;
  design.Beta = 1e-3;
  TrackedCrosstalk::Settings on, off;
  off.Track = false;
  TrackedCrosstalk tracked(lookup, standard(), calibrated, design, on, 128);
  TrackedCrosstalk fixed(lookup, standard(), calibrated, design, off, 128);
  const double fs = lookup.sampleRate();
  const int blocks = static_cast<int>(std::ceil(1.0 * fs / 128));
  double worstTracked = 1e9, lastFixed = 0;
  for (int b = 1; b <= blocks; ++b)
  {
    const double t = b * 128 / fs;
    tracked.setHead(headAt(t));
    fixed.setHead(headAt(t));
    if (b % 43 != 0 && b != blocks)
    {
      continue;
    }
    const auto truth = CrosstalkCanceller::plant(lookup,
      TrackedCrosstalk::geometryFor(standard(), calibrated, headAt(t)),
      kemarSet->taps() + 32);
    const double st = CrosstalkCanceller::separation(truth, tracked.filters()).MeanDb;
    const double sf = CrosstalkCanceller::separation(truth, fixed.filters()).MeanDb;
    worstTracked = std::min(worstTracked, st);
    lastFixed = sf;
    EXPECT_GE(st, 40.0) << "tracked, t = " << t;
  }
  std::cout << "moving head: tracked separation >= " << worstTracked << " dB; untracked at the end "
            << lastFixed << " dB; " << tracked.designs() << " designs in " << blocks << " blocks\n";
  EXPECT_LT(lastFixed, 20.0) << "without tracking the separation must drop";
  EXPECT_EQ(fixed.designs(), 1);
  EXPECT_GT(tracked.designs(), blocks / 2);
}

TEST(TrackedCrosstalk, FeedsRenderedAlongTheMovementSeparateAtTheEars)
{
  PX_REQUIRE_KEMAR(0);
  const parallax::HrtfLookup lookup(*kemarSet);
  const double fs = lookup.sampleRate();
  CrosstalkCanceller::Settings design;
  // The end pose's plant: the ears hear the loudspeakers through it.
  const auto end = CrosstalkCanceller::plant(lookup,
    TrackedCrosstalk::geometryFor(standard(), calibrated, headAt(1.0)),
    kemarSet->taps() + 32);
  const int n = static_cast<int>(2.0 * fs) / 128 * 128;
  std::mt19937 rng(9);
  std::normal_distribution<float> g(0.0f, 0.1f);
  std::vector<float> x(static_cast<std::size_t>(n));
  for (auto& v : x)
  {
    v = g(rng);
  }
  const std::vector<float> zero(128, 0.0f);
  // track: redesign along the movement; !track: keep the calibration's filters; matched: the
  // head was at the end pose all along (the best these filters can do, the reference).
  auto separation = [&](bool track, bool matched)
  {
    TrackedCrosstalk::Settings ts;
    ts.Track = track || matched;
    TrackedCrosstalk ctc(lookup, standard(), calibrated, design, ts, 128);
    const int taps = static_cast<int>(end.Ir[0][0].size());
    // ear e hears sum_s O[e][s] * feed_s
    parallax::PartitionedConvolver conv[2][2] = { { { 128, taps }, { 128, taps } },
      { { 128, taps }, { 128, taps } } };
    for (int e = 0; e < 2; ++e)
    {
      for (int s = 0; s < 2; ++s)
      {
        conv[e][s].setFilter(end.Ir[e][s].data(), taps);
      }
    }
    std::vector<float> sl(128), sr(128), a(128), b(128);
    double ipsi = 0, contra = 0;
    for (int i = 0; i < n; i += 128)
    {
      ctc.setHead(matched ? headAt(1.0) : headAt((i + 128) / fs));
      // Only the left ear's programme: the right ear should hear nothing.
      ctc.process(x.data() + i, zero.data(), sl.data(), sr.data());
      float ears[2][128];
      for (int e = 0; e < 2; ++e)
      {
        conv[e][0].process(sl.data(), a.data());
        conv[e][1].process(sr.data(), b.data());
        for (int k = 0; k < 128; ++k)
        {
          ears[e][k] = a[static_cast<std::size_t>(k)] + b[static_cast<std::size_t>(k)];
        }
      }
      // From 0.25 s after the head stopped (filters and plant settled).
      if (i >= static_cast<int>(1.25 * fs))
      {
        for (int k = 0; k < 128; ++k)
        {
          ipsi += ears[0][k] * ears[0][k];
          contra += ears[1][k] * ears[1][k];
        }
      }
    }
    return 10 * std::log10(ipsi / contra);
  };
  const double tracked = separation(true, false), fixed = separation(false, false);
  const double matched = separation(false, true);
  std::cout << "time domain, left-ear programme heard at the end pose (broadband energy "
               "ratio): matched "
            << matched << " dB, tracked " << tracked << " dB, untracked " << fixed << " dB\n";
  EXPECT_GT(matched, 20.0);
  EXPECT_NEAR(tracked, matched, 1.0);
  EXPECT_LT(fixed, matched - 15.0);
}

namespace
{
// The plant of a head pose computed the other way round: the loudspeakers' world positions,
// taken into the head frame by the pose's inverse; direction, path length and 1/r from there.
CrosstalkCanceller::Plant geometricPlant(const parallax::HrtfLookup& lookup,
  const Transform& head,
  int taps)
{
  CrosstalkCanceller::Plant p;
  p.SampleRate = lookup.sampleRate();
  const double az[2] = { 30, -30 };
  for (int s = 0; s < 2; ++s)
  {
    const double a = az[s] * 3.14159265358979323846 / 180;
    // Head frame x right, y up, -z forward: 2 m away in the horizontal plane.
    const parallax::Vec3 world =
      calibrated.applyPoint({ -2.0 * std::sin(a), 0.0, -2.0 * std::cos(a) });
    const parallax::Vec3 h = head.inverse().applyPoint(world);
    const double front = -h[2], left = -h[0], up = h[1];
    const double dist = std::sqrt(front * front + left * left + up * up);
    const double azimuth = std::atan2(left, front) * 180 / 3.14159265358979323846;
    const double elevation = std::atan2(up, std::hypot(front, left)) * 180 / 3.14159265358979323846;
    const double extra = (dist - 2.0) / 343.0 * lookup.sampleRate();
    for (int e = 0; e < 2; ++e)
    {
      p.Ir[e][s] = lookup.response(azimuth, elevation, e, taps, extra);
      for (float& v : p.Ir[e][s])
      {
        v *= static_cast<float>(2.0 / dist);
      }
    }
  }
  return p;
}

Transform pose(double x, double y, double z, double yaw, double pitch, double roll)
{
  return calibrated * Transform::translation({ x, y, z }) * Transform::rotation(yaw, { 0, 1, 0 }) *
         Transform::rotation(pitch, { 1, 0, 0 }) * Transform::rotation(roll, { 0, 0, 1 });
}
}

TEST(TrackedCrosstalk, FullHeadPoseMatchesTheGeometricPaths)
{
  PX_REQUIRE_KEMAR(0);
  const parallax::HrtfLookup lookup(*kemarSet);
  const int taps = kemarSet->taps() + 32;
  // The angles and the 3-D shift come back from a pose.
  const auto g =
    TrackedCrosstalk::geometryFor(standard(), calibrated, pose(-0.04, 0.05, -0.03, 20, -10, 6));
  EXPECT_NEAR(g.HeadYaw, 20, 1e-9);
  EXPECT_NEAR(g.HeadPitch, -10, 1e-9);
  EXPECT_NEAR(g.HeadRoll, 6, 1e-9);
  EXPECT_NEAR(g.ShiftLeft, 0.04, 1e-12);
  EXPECT_NEAR(g.ShiftUp, 0.05, 1e-12);
  EXPECT_NEAR(g.ShiftFront, 0.03, 1e-12);
  // Raised by 10 cm: both paths grow by sqrt(2^2 + 0.1^2) - 2 = 2.498 mm (0.321 samples at
  // 44.1 kHz), seen by the plant as a delay of every response.
  {
    const auto raised =
      TrackedCrosstalk::geometryFor(standard(), calibrated, pose(0, 0.1, 0, 0, 0, 0));
    const auto p = CrosstalkCanceller::plant(lookup, raised, taps);
    const double samples = (std::sqrt(4.01) - 2.0) / 343.0 * lookup.sampleRate();
    EXPECT_NEAR(samples, 0.3212, 1e-3);
    const auto level =
      lookup.response(30, std::atan2(-0.1, 2.0) * 180 / 3.14159265358979323846, 0, taps, samples);
    double worst = 0;
    for (std::size_t i = 0; i < level.size(); ++i)
    {
      const double d = p.Ir[0][0][i] - level[i] * static_cast<float>(2.0 / std::sqrt(4.01));
      worst = std::max(worst, std::fabs(d));
    }
    EXPECT_LT(worst, 1e-6);
  }
  // Poses with pitch, roll and 3-D shifts: the plant equals the geometric one.
  for (const Transform& head : { pose(0, 0.1, 0, 0, 0, 0),
         pose(0, 0, 0, 0, 15, 0),
         pose(0, 0, 0, 0, 0, 10),
         pose(0.05, -0.04, 0.08, 20, -10, 5) })
  {
    const auto p = CrosstalkCanceller::plant(
      lookup, TrackedCrosstalk::geometryFor(standard(), calibrated, head), taps);
    const auto ref = geometricPlant(lookup, head, taps);
    double worst = 0, peak = 0;
    for (int e = 0; e < 2; ++e)
    {
      for (int s = 0; s < 2; ++s)
      {
        for (std::size_t i = 0; i < ref.Ir[e][s].size(); ++i)
        {
          worst = std::max(worst, static_cast<double>(std::fabs(p.Ir[e][s][i] - ref.Ir[e][s][i])));
          peak = std::max(peak, static_cast<double>(std::fabs(ref.Ir[e][s][i])));
        }
      }
    }
    EXPECT_LT(worst, 1e-5 * peak);
  }
}

TEST(TrackedCrosstalk, PitchRollAndHeightAreTracked)
{
  PX_REQUIRE_KEMAR(0);
  const parallax::HrtfLookup lookup(*kemarSet);
  const int taps = kemarSet->taps() + 32;
  CrosstalkCanceller::Settings design;
  for (const Transform& head :
    { pose(0, 0.06, 0, 0, 0, 0), pose(0, 0, 0, 0, 12, 0), pose(0, 0, 0, 0, 0, 10) })
  {
    TrackedCrosstalk::Settings ts;
    TrackedCrosstalk ctc(lookup, standard(), calibrated, design, ts, 128);
    ctc.setHead(head);
    EXPECT_EQ(ctc.designs(), 2);
    const auto now = TrackedCrosstalk::geometryFor(standard(), calibrated, head);
    const auto truth = CrosstalkCanceller::plant(lookup, now, taps);
    // Tracking only yaw and the horizontal shift (as before): pitch, roll, height ignored.
    auto flat = now;
    flat.HeadPitch = flat.HeadRoll = flat.ShiftUp = 0;
    const auto flatFilters =
      CrosstalkCanceller::designClosedForm(CrosstalkCanceller::plant(lookup, flat, taps), design);
    const double full = CrosstalkCanceller::separation(truth, ctc.filters()).MeanDb;
    const double partial = CrosstalkCanceller::separation(truth, flatFilters).MeanDb;
    std::cout << "pitch " << now.HeadPitch << ", roll " << now.HeadRoll << ", up " << now.ShiftUp
              << ": separation tracked " << full << " dB, yaw/horizontal only " << partial
              << " dB\n";
    EXPECT_GE(full, 40.0);
    EXPECT_LT(partial, full - 10.0);
  }
}
