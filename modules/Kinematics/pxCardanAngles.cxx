// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxCardanAngles.h"

#include "pxError.h"

#include <algorithm>
#include <cmath>

namespace parallax
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

Rotation3 multiply(const Rotation3& a, const Rotation3& b)
{
  Rotation3 c{};
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      double s = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        s += a[3 * i + k] * b[3 * k + j];
      }
      c[3 * i + j] = s;
    }
  }
  return c;
}

Rotation3 elemental(int axis, double radians)
{
  const double c = std::cos(radians);
  const double s = std::sin(radians);
  switch (axis)
  {
    case 0:
      return { 1, 0, 0, 0, c, -s, 0, s, c };
    case 1:
      return { c, 0, s, 0, 1, 0, -s, 0, c };
    default:
      return { c, -s, 0, s, c, 0, 0, 0, 1 };
  }
}

/** Intrinsic decomposition R = R_i(a) R_j(b) R_k(c) for distinct axes i, j, k. */
std::array<double, 3> intrinsicAngles(const Rotation3& r, int i, int j, int k)
{
  // +1 for the cyclic orders XYZ, YZX, ZXY; -1 for the others.
  const double s = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;
  auto at = [&r](int row, int col) { return r[3 * row + col]; };
  const double sb = std::clamp(s * at(i, k), -1.0, 1.0);
  double a;
  double b = std::asin(sb);
  double c;
  if (std::hypot(at(i, i), at(i, j)) < 1e-9) // cos(b): gimbal lock
  {
    b = sb > 0 ? Pi / 2 : -Pi / 2;
    c = 0.0;
    a = std::atan2(s * at(k, j), at(j, j));
  }
  else
  {
    a = std::atan2(-s * at(j, k), at(k, k));
    c = std::atan2(-s * at(i, j), at(i, i));
  }
  return { a, b, c };
}

double toDegrees(double radians)
{
  double d = radians * 180.0 / Pi;
  if (d <= -180.0)
  {
    d += 360.0;
  }
  return d;
}
} // namespace

CardanSequence CardanSequence::parse(const std::string& text)
{
  CardanSequence seq;
  const bool upper =
    text.size() == 3 &&
    std::all_of(text.begin(), text.end(), [](char ch) { return ch >= 'X' && ch <= 'Z'; });
  const bool lower =
    text.size() == 3 &&
    std::all_of(text.begin(), text.end(), [](char ch) { return ch >= 'x' && ch <= 'z'; });
  if (!upper && !lower)
  {
    throw Error("",
      "Cardan sequence '" + text +
        "': expected three axis letters, upper case (intrinsic, e.g. XYZ) or lower case "
        "(extrinsic, e.g. zyx)");
  }
  for (int n = 0; n < 3; ++n)
  {
    seq.Axes[n] = upper ? text[n] - 'X' : text[n] - 'x';
  }
  if (seq.Axes[0] == seq.Axes[1] || seq.Axes[1] == seq.Axes[2] || seq.Axes[0] == seq.Axes[2])
  {
    throw Error("",
      "Cardan sequence '" + text +
        "': the three axes must differ (Euler sequences such as ZXZ are not Cardan)");
  }
  seq.Intrinsic = upper;
  return seq;
}

std::string CardanSequence::name() const
{
  std::string s;
  for (int a : this->Axes)
  {
    s += static_cast<char>((this->Intrinsic ? 'X' : 'x') + a);
  }
  return s;
}

std::array<double, 3> cardanAngles(const Rotation3& r, const CardanSequence& seq)
{
  std::array<double, 3> rad;
  if (seq.Intrinsic)
  {
    rad = intrinsicAngles(r, seq.Axes[0], seq.Axes[1], seq.Axes[2]);
  }
  else
  {
    // Extrinsic a-b-c equals intrinsic c-b-a with the angles reversed.
    const auto rev = intrinsicAngles(r, seq.Axes[2], seq.Axes[1], seq.Axes[0]);
    rad = { rev[2], rev[1], rev[0] };
  }
  return { toDegrees(rad[0]), toDegrees(rad[1]), toDegrees(rad[2]) };
}

Rotation3 cardanRotation(const std::array<double, 3>& degrees, const CardanSequence& seq)
{
  const Rotation3 r1 = elemental(seq.Axes[0], degrees[0] * Pi / 180.0);
  const Rotation3 r2 = elemental(seq.Axes[1], degrees[1] * Pi / 180.0);
  const Rotation3 r3 = elemental(seq.Axes[2], degrees[2] * Pi / 180.0);
  return seq.Intrinsic ? multiply(multiply(r1, r2), r3) : multiply(multiply(r3, r2), r1);
}

Rotation3 relativeRotation(const Rotation3& proximal, const Rotation3& distal)
{
  Rotation3 t{};
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      t[3 * i + j] = proximal[3 * j + i];
    }
  }
  return multiply(t, distal);
}
} // namespace parallax
