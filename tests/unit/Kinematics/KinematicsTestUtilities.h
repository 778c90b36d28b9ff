// SPDX-License-Identifier: GPL-3.0-or-later
// Synthetic marker trials with known motion for the Kinematics tests.
#ifndef KinematicsTestUtilities_h
#define KinematicsTestUtilities_h

#include "pxCardanAngles.h"
#include "pxMarkerTrial.h"

#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace kintest
{
inline std::array<double, 3> apply(const parallax::Rotation3& r,
  const std::array<double, 3>& p,
  const std::array<double, 3>& x)
{
  std::array<double, 3> y;
  for (int k = 0; k < 3; ++k)
  {
    y[k] = r[3 * k] * x[0] + r[3 * k + 1] * x[1] + r[3 * k + 2] * x[2] + p[k];
  }
  return y;
}

/** The known motion of frame f: angles in degrees (intrinsic XYZ) and a position in mm. */
struct Motion
{
  std::array<double, 3> Angles;
  std::array<double, 3> Position;
};

inline Motion thighMotion(std::size_t f)
{
  const double t = 0.01 * static_cast<double>(f);
  return { { 40.0 * std::sin(2.0 * t), 15.0 * std::cos(3.0 * t), 25.0 * std::sin(t) },
    { 800.0 + 300.0 * t, 100.0 * std::sin(t), 900.0 + 20.0 * std::cos(4.0 * t) } };
}

/** Relative knee rotation (XYZ, degrees) of the shank in the thigh frame. */
inline std::array<double, 3> kneeAngles(std::size_t f)
{
  const double t = 0.01 * static_cast<double>(f);
  return { 60.0 * std::sin(1.5 * t), 8.0 * std::sin(t), -12.0 * std::cos(2.0 * t) };
}

/** Local marker coordinates (mm) of a 4-marker thigh and a 3-marker shank. */
inline std::vector<std::array<double, 3>> thighLocal()
{
  return { { 0, 0, 0 }, { 90, 10, -20 }, { 10, 70, 15 }, { 40, 30, 110 } };
}
inline std::vector<std::array<double, 3>> shankLocal()
{
  return { { 0, 0, -300 }, { 60, 20, -380 }, { -20, 70, -350 } };
}

/**
 * A trial with markers T1..T4 on the thigh and S1..S3 on the shank, which rotates with the
 * knee angles about the knee at the thigh origin. frames == 1 and static == true give the
 * static trial with identity poses.
 */
inline parallax::MarkerTrial makeTrial(std::size_t frames,
  bool staticPose,
  double noiseSigma = 0.0,
  unsigned seed = 1)
{
  parallax::MarkerTrial trial;
  trial.Labels = { "T1", "T2", "T3", "T4", "S1", "S2", "S3" };
  trial.Rate = 100.0;
  trial.Units = "mm";
  trial.resize(frames, trial.Labels.size());
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noiseSigma > 0 ? noiseSigma : 1.0);
  const auto xyz = parallax::CardanSequence::parse("XYZ");
  for (std::size_t f = 0; f < frames; ++f)
  {
    parallax::Rotation3 r{ 1, 0, 0, 0, 1, 0, 0, 0, 1 };
    std::array<double, 3> p{ 0, 0, 0 };
    parallax::Rotation3 knee{ 1, 0, 0, 0, 1, 0, 0, 0, 1 };
    if (!staticPose)
    {
      const Motion m = thighMotion(f);
      r = parallax::cardanRotation(m.Angles, xyz);
      p = m.Position;
      knee = parallax::cardanRotation(kneeAngles(f), xyz);
    }
    std::size_t marker = 0;
    for (const auto& x : thighLocal())
    {
      const auto y = apply(r, p, x);
      float* out = trial.position(f, marker++);
      for (int k = 0; k < 3; ++k)
      {
        out[k] = static_cast<float>(y[k] + (noiseSigma > 0 ? noise(rng) : 0.0));
      }
    }
    for (const auto& x : shankLocal())
    {
      const auto y = apply(r, p, apply(knee, { 0, 0, 0 }, x));
      float* out = trial.position(f, marker++);
      for (int k = 0; k < 3; ++k)
      {
        out[k] = static_cast<float>(y[k] + (noiseSigma > 0 ? noise(rng) : 0.0));
      }
    }
  }
  return trial;
}

inline void removeSample(parallax::MarkerTrial& trial, std::size_t frame, std::size_t marker)
{
  float* p = trial.position(frame, marker);
  p[0] = p[1] = p[2] = std::nanf("");
}
} // namespace kintest

#endif
