// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxHrtfLookup.h"

#include "pxAlignedVector.h"
#include "pxError.h"
#include "pxFft.h"
#include "pxHrtfAnalysis.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace parallax
{
namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr int CellStep = 5;
constexpr int AzCells = 360 / CellStep;
constexpr int ElCells = 180 / CellStep + 1;

int nextPow2(int n)
{
  int s = 1;
  while (s < n)
  {
    s *= 2;
  }
  return s;
}

int cellOf(double azimuth, double elevation)
{
  double az = std::fmod(azimuth, 360.0);
  if (az < 0)
  {
    az += 360.0;
  }
  const int a = std::min(AzCells - 1, static_cast<int>(std::lround(az / CellStep)) % AzCells);
  const int e =
    std::clamp(static_cast<int>(std::lround((elevation + 90.0) / CellStep)), 0, ElCells - 1);
  return e * AzCells + a;
}

// The minimum-phase version of x (real cepstrum, folded to causal), n samples long.
std::vector<float> minimumPhase(const float* x, int len, int n)
{
  const int m = nextPow2(std::max(8 * len, 4096));
  RealFft fft(m);
  const int bins = fft.bins();
  AlignedFloats buf(static_cast<std::size_t>(m), 0.0f);
  AlignedComplex spec(static_cast<std::size_t>(bins));
  std::copy(x, x + len, buf.begin());
  fft.forward(buf.data(), spec.data());
  double peak = 0;
  for (const auto& c : spec)
  {
    peak = std::max(peak, static_cast<double>(std::abs(c)));
  }
  const double floor = std::max(peak * 1e-5, 1e-30); // -100 dB: keeps log finite in notches
  for (auto& c : spec)
  {
    c = static_cast<float>(std::log(std::max(static_cast<double>(std::abs(c)), floor)));
  }
  fft.inverse(spec.data(), buf.data()); // real cepstrum
  for (int i = 1; i < m / 2; ++i)
  {
    buf[static_cast<std::size_t>(i)] *= 2.0f;
    buf[static_cast<std::size_t>(m - i)] = 0.0f;
  }
  fft.forward(buf.data(), spec.data());
  for (auto& c : spec)
  {
    c = std::exp(c);
  }
  fft.inverse(spec.data(), buf.data());
  return std::vector<float>(buf.begin(), buf.begin() + n);
}

// x shifted by s samples (positive: later) with an exact frequency-domain phase ramp on a
// zero-padded buffer of size m; the result is n samples long.
std::vector<float> shifted(const float* x, int len, double s, int n)
{
  const int m = nextPow2(2 * std::max(len, n) + static_cast<int>(std::ceil(std::fabs(s))) + 64);
  RealFft fft(m);
  AlignedFloats buf(static_cast<std::size_t>(m), 0.0f);
  AlignedComplex spec(static_cast<std::size_t>(fft.bins()));
  std::copy(x, x + len, buf.begin());
  fft.forward(buf.data(), spec.data());
  for (int k = 0; k < fft.bins(); ++k)
  {
    const double phi = -2.0 * Pi * k * s / m;
    spec[k] *=
      std::complex<float>(static_cast<float>(std::cos(phi)), static_cast<float>(std::sin(phi)));
  }
  if (m % 2 == 0)
  {
    // The Nyquist bin of a real signal must stay real.
    spec[static_cast<std::size_t>(m / 2)] = std::real(spec[static_cast<std::size_t>(m / 2)]);
  }
  fft.inverse(spec.data(), buf.data());
  return std::vector<float>(buf.begin(), buf.begin() + n);
}
}

HrtfLookup::HrtfLookup(const HrtfSet& set)
  : Set(set)
{
  if (set.size() < 1)
  {
    throw Error(set.path(), "no directions");
  }
  const int n = set.taps();
  const int count = set.size();
  this->Delays.resize(static_cast<std::size_t>(2 * count));
  double minDelay = 1e30;
  for (int i = 0; i < count; ++i)
  {
    for (int ear = 0; ear < 2; ++ear)
    {
      minDelay = std::min(minDelay, HrtfAnalysis::onset(set.ir(i, ear), n));
    }
  }
  // The minimum-phase responses are as long as the IRs less their shortest delay.
  this->AlignedTaps = std::max(16, n - static_cast<int>(std::floor(minDelay)));
  this->Aligned.resize(static_cast<std::size_t>(2 * count) * this->AlignedTaps);
  for (int i = 0; i < count; ++i)
  {
    for (int ear = 0; ear < 2; ++ear)
    {
      const std::vector<float> a = minimumPhase(set.ir(i, ear), n, this->AlignedTaps);
      // The delay put back: onset of the measured IR less that of its minimum-phase version.
      this->Delays[2 * i + ear] = std::max(0.0,
        HrtfAnalysis::onset(set.ir(i, ear), n) - HrtfAnalysis::onset(a.data(), this->AlignedTaps));
      std::copy(a.begin(),
        a.end(),
        this->Aligned.begin() + static_cast<std::ptrdiff_t>((2 * i + ear) * this->AlignedTaps));
    }
  }
  this->Unit.resize(static_cast<std::size_t>(3 * count));
  for (int i = 0; i < count; ++i)
  {
    sofaDirectionVector(
      set.directions()[i].Azimuth, set.directions()[i].Elevation, this->Unit.data() + 3 * i);
  }
  // Candidate lists: the 16 measured directions nearest to each cell centre.
  this->Cells.resize(static_cast<std::size_t>(AzCells * ElCells));
  std::vector<int> order(static_cast<std::size_t>(count));
  std::vector<double> dots(static_cast<std::size_t>(count));
  for (int e = 0; e < ElCells; ++e)
  {
    for (int a = 0; a < AzCells; ++a)
    {
      double c[3];
      sofaDirectionVector(a * CellStep, e * CellStep - 90.0, c);
      for (int i = 0; i < count; ++i)
      {
        dots[i] =
          c[0] * this->Unit[3 * i] + c[1] * this->Unit[3 * i + 1] + c[2] * this->Unit[3 * i + 2];
      }
      std::iota(order.begin(), order.end(), 0);
      const int k = std::min(16, count);
      std::partial_sort(order.begin(),
        order.begin() + k,
        order.end(),
        [&](int x, int y) { return dots[x] > dots[y]; });
      auto& cell = this->Cells[static_cast<std::size_t>(e * AzCells + a)];
      for (int j = 0; j < 16; ++j)
      {
        cell[j] = order[std::min(j, k - 1)];
      }
    }
  }
}

const float* HrtfLookup::alignedIr(int index, int ear) const
{
  return this->Aligned.data() + static_cast<std::size_t>(2 * index + ear) * this->AlignedTaps;
}

HrtfLookup::Weights HrtfLookup::weights(double azimuth, double elevation) const
{
  double q[3];
  sofaDirectionVector(azimuth, elevation, q);
  const auto& cell = this->Cells[static_cast<std::size_t>(cellOf(azimuth, elevation))];
  // The four nearest candidates (largest dot products; duplicates in short sets skipped).
  std::array<int, 4> best{ { -1, -1, -1, -1 } };
  std::array<double, 4> dot{ { -2, -2, -2, -2 } };
  for (int j = 0; j < 16; ++j)
  {
    const int i = cell[j];
    if (std::find(best.begin(), best.end(), i) != best.end())
    {
      continue;
    }
    const double* ui = this->Unit.data() + 3 * i;
    const double d = q[0] * ui[0] + q[1] * ui[1] + q[2] * ui[2];
    for (int s = 0; s < 4; ++s)
    {
      if (d > dot[s])
      {
        for (int v = 3; v > s; --v)
        {
          dot[v] = dot[v - 1];
          best[v] = best[v - 1];
        }
        dot[s] = d;
        best[s] = i;
        break;
      }
    }
  }
  // Angles of those four only (atan2 of |q x u| and q.u: accurate near 0).
  std::array<double, 4> angle{ { 1e9, 1e9, 1e9, 1e9 } };
  for (int s = 0; s < 4; ++s)
  {
    if (best[s] < 0)
    {
      continue;
    }
    const double* ui = this->Unit.data() + 3 * best[s];
    const double cx = q[1] * ui[2] - q[2] * ui[1], cy = q[2] * ui[0] - q[0] * ui[2],
                 cz = q[0] * ui[1] - q[1] * ui[0];
    angle[s] = std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), dot[s]);
  }
  Weights w;
  if (angle[0] < 1e-5 || best[1] < 0)
  {
    w.Index[0] = best[0];
    w.Weight[0] = 1.0f;
    w.Count = 1;
    return w;
  }
  const double cut = best[3] >= 0 ? 1.0 / angle[3] : 0.0;
  double sum = 0;
  std::array<double, 3> raw{ { 0, 0, 0 } };
  for (int s = 0; s < 3 && best[s] >= 0; ++s)
  {
    raw[s] = std::max(0.0, 1.0 / angle[s] - cut);
    sum += raw[s];
    w.Index[s] = best[s];
    w.Count = s + 1;
  }
  for (int s = 0; s < w.Count; ++s)
  {
    w.Weight[s] = static_cast<float>(sum > 0 ? raw[s] / sum : 1.0 / w.Count);
  }
  return w;
}

void HrtfLookup::interpolate(double azimuth,
  double elevation,
  float* left,
  float* right,
  double& delayLeft,
  double& delayRight) const
{
  const Weights w = this->weights(azimuth, elevation);
  const int n = this->AlignedTaps;
  std::fill(left, left + n, 0.0f);
  std::fill(right, right + n, 0.0f);
  delayLeft = delayRight = 0;
  for (int s = 0; s < w.Count; ++s)
  {
    const float g = w.Weight[s];
    const float* l = this->alignedIr(w.Index[s], 0);
    const float* r = this->alignedIr(w.Index[s], 1);
    for (int i = 0; i < n; ++i)
    {
      left[i] += g * l[i];
      right[i] += g * r[i];
    }
    delayLeft += g * this->delay(w.Index[s], 0);
    delayRight += g * this->delay(w.Index[s], 1);
  }
}

std::vector<float> HrtfLookup::response(double azimuth,
  double elevation,
  int ear,
  int n,
  double extraDelay) const
{
  const Weights w = this->weights(azimuth, elevation);
  if (w.Count == 1 && extraDelay != 0)
  {
    return shifted(this->Set.ir(w.Index[0], ear), this->Set.taps(), extraDelay, n);
  }
  if (w.Count == 1)
  {
    std::vector<float> out(static_cast<std::size_t>(n), 0.0f);
    const float* ir = this->Set.ir(w.Index[0], ear);
    std::copy(ir, ir + std::min(n, this->Set.taps()), out.begin());
    return out;
  }
  std::vector<float> l(static_cast<std::size_t>(this->AlignedTaps));
  std::vector<float> r(l.size());
  double dl = 0, dr = 0;
  this->interpolate(azimuth, elevation, l.data(), r.data(), dl, dr);
  return shifted(
    ear == 0 ? l.data() : r.data(), this->AlignedTaps, (ear == 0 ? dl : dr) + extraDelay, n);
}
} // namespace parallax
