// SPDX-License-Identifier: GPL-3.0-or-later
// Cardan sequences: round trips, VTK's own rotation composition as the reference, gimbal lock.
#include "pxCardanAngles.h"
#include "pxError.h"

#include <gtest/gtest.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkTransform.h>

#include <random>

using namespace parallax;

namespace
{
const char* const Sequences[] = { "XYZ",
  "XZY",
  "YXZ",
  "YZX",
  "ZXY",
  "ZYX",
  "xyz",
  "xzy",
  "yxz",
  "yzx",
  "zxy",
  "zyx" };
}

TEST(CardanAngles, RoundTripEverySequence)
{
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> outer(-179.0, 179.0);
  std::uniform_real_distribution<double> middle(-89.0, 89.0);
  for (const char* name : Sequences)
  {
    SCOPED_TRACE(name);
    const CardanSequence seq = CardanSequence::parse(name);
    EXPECT_EQ(seq.name(), name);
    for (int i = 0; i < 500; ++i)
    {
      const std::array<double, 3> a{ outer(rng), middle(rng), outer(rng) };
      const auto back = cardanAngles(cardanRotation(a, seq), seq);
      for (int k = 0; k < 3; ++k)
      {
        ASSERT_NEAR(back[k], a[k], 1e-9);
      }
    }
  }
}

TEST(CardanAngles, MatchesVtkTransformComposition)
{
  // vtkTransform in PreMultiply mode: RotateZ(c), RotateY(b), RotateX(a) builds Rz Ry Rx,
  // i.e. intrinsic ZYX with angles (c, b, a) and extrinsic xyz with (a, b, c).
  vtkNew<vtkTransform> t;
  t->PreMultiply();
  t->RotateZ(30.0);
  t->RotateY(-20.0);
  t->RotateX(75.0);
  Rotation3 r{};
  for (int i = 0; i < 9; ++i)
  {
    r[i] = t->GetMatrix()->GetElement(i / 3, i % 3);
  }
  const auto zyx = cardanAngles(r, CardanSequence::parse("ZYX"));
  EXPECT_NEAR(zyx[0], 30.0, 1e-9);
  EXPECT_NEAR(zyx[1], -20.0, 1e-9);
  EXPECT_NEAR(zyx[2], 75.0, 1e-9);
  const auto xyz = cardanAngles(r, CardanSequence::parse("xyz"));
  EXPECT_NEAR(xyz[0], 75.0, 1e-9);
  EXPECT_NEAR(xyz[1], -20.0, 1e-9);
  EXPECT_NEAR(xyz[2], 30.0, 1e-9);
}

TEST(CardanAngles, GimbalLockAndRelativeRotation)
{
  const CardanSequence seq = CardanSequence::parse("XYZ");
  const Rotation3 r = cardanRotation({ 25.0, 90.0, 15.0 }, seq);
  const auto a = cardanAngles(r, seq);
  EXPECT_NEAR(a[1], 90.0, 1e-6);
  EXPECT_EQ(a[2], 0.0);
  // Only a1 + a3 is defined at +90 degrees for XYZ: the angles still reproduce R.
  const Rotation3 back = cardanRotation(a, seq);
  for (int i = 0; i < 9; ++i)
  {
    EXPECT_NEAR(back[i], r[i], 1e-9);
  }
  const Rotation3 prox = cardanRotation({ 10, 20, 30 }, seq);
  const Rotation3 knee = cardanRotation({ 45, -5, 3 }, seq);
  Rotation3 dist{};
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      for (int k = 0; k < 3; ++k)
      {
        dist[3 * i + j] += prox[3 * i + k] * knee[3 * k + j];
      }
    }
  }
  const auto rel = cardanAngles(relativeRotation(prox, dist), seq);
  EXPECT_NEAR(rel[0], 45.0, 1e-9);
  EXPECT_NEAR(rel[1], -5.0, 1e-9);
  EXPECT_NEAR(rel[2], 3.0, 1e-9);
}

TEST(CardanAngles, RejectsNonCardan)
{
  for (const char* bad : { "XYX", "ZXZ", "XY", "XYZW", "xYz", "abc" })
  {
    EXPECT_THROW(CardanSequence::parse(bad), Error) << bad;
  }
}
