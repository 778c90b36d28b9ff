// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxCrosstalkCanceller.h"

#include "pxAlignedVector.h"
#include "pxError.h"
#include "pxFft.h"
#include "pxHrtfLookup.h"

#include <algorithm>
#include <cmath>
#include <complex>

namespace parallax
{
namespace
{
constexpr double Pi = 3.14159265358979323846;
using cd = std::complex<double>;

struct Spectra
{
  int Size = 0;
  std::array<std::array<std::vector<cd>, 2>, 2> H; // [row][col], Size/2+1 bins
};

Spectra transform(const std::array<std::array<std::vector<float>, 2>, 2>& ir, int size)
{
  Spectra s;
  s.Size = size;
  RealFft fft(size);
  AlignedFloats buf(static_cast<std::size_t>(size));
  AlignedComplex spec(static_cast<std::size_t>(fft.bins()));
  for (int i = 0; i < 2; ++i)
  {
    for (int j = 0; j < 2; ++j)
    {
      std::fill(buf.begin(), buf.end(), 0.0f);
      const auto& x = ir[i][j];
      if (static_cast<int>(x.size()) > size)
      {
        throw Error("crosstalk cancellation",
          "a response of " + std::to_string(x.size()) + " taps does not fit " +
            std::to_string(size) + " taps");
      }
      std::copy(x.begin(), x.end(), buf.begin());
      fft.forward(buf.data(), spec.data());
      s.H[i][j].assign(spec.begin(), spec.end());
    }
  }
  return s;
}

void checkPlant(const CrosstalkCanceller::Plant& plant)
{
  if (!(plant.SampleRate > 0))
  {
    throw Error("crosstalk cancellation", "plant has no sample rate");
  }
  for (const auto& row : plant.Ir)
  {
    for (const auto& ir : row)
    {
      if (ir.empty())
      {
        throw Error("crosstalk cancellation", "plant response missing");
      }
    }
  }
}

void checkSettings(const CrosstalkCanceller::Settings& s)
{
  if (s.Taps < 64 || s.Taps > (1 << 20) || (s.Taps & (s.Taps - 1)) != 0)
  {
    throw Error("crosstalk cancellation", "filter length must be a power of two >= 64");
  }
  if (!(s.Beta >= 0) || !std::isfinite(s.Beta))
  {
    throw Error("crosstalk cancellation", "beta must be a finite value >= 0");
  }
  if (s.ModellingDelay >= s.Taps)
  {
    throw Error("crosstalk cancellation", "modelling delay must be shorter than the filters");
  }
}

// Closed-form regularised inverse of one bin, times the modelling delay phase.
void closedForm(const cd h[2][2], double beta, cd phase, cd c[2][2])
{
  // A = H^H H + beta I; C = A^-1 H^H.
  cd a[2][2];
  for (int i = 0; i < 2; ++i)
  {
    for (int j = 0; j < 2; ++j)
    {
      a[i][j] = std::conj(h[0][i]) * h[0][j] + std::conj(h[1][i]) * h[1][j];
    }
    a[i][i] += beta;
  }
  const cd det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
  if (std::abs(det) == 0.0)
  {
    c[0][0] = c[0][1] = c[1][0] = c[1][1] = 0.0;
    return;
  }
  const cd inv[2][2] = { { a[1][1] / det, -a[0][1] / det }, { -a[1][0] / det, a[0][0] / det } };
  for (int i = 0; i < 2; ++i)
  {
    for (int j = 0; j < 2; ++j)
    {
      c[i][j] = (inv[i][0] * std::conj(h[j][0]) + inv[i][1] * std::conj(h[j][1])) * phase;
    }
  }
}

CrosstalkCanceller::Filters finishFilters(const CrosstalkCanceller::Plant& plant,
  int size,
  int delay,
  const std::array<std::array<std::vector<cd>, 2>, 2>& c)
{
  CrosstalkCanceller::Filters f;
  f.SampleRate = plant.SampleRate;
  f.Taps = size;
  f.ModellingDelay = delay;
  f.Bins = size / 2 + 1;
  RealFft fft(size);
  AlignedComplex spec(static_cast<std::size_t>(fft.bins()));
  AlignedFloats out(static_cast<std::size_t>(size));
  double gain = 0;
  for (int i = 0; i < 2; ++i)
  {
    for (int j = 0; j < 2; ++j)
    {
      for (int k = 0; k < fft.bins(); ++k)
      {
        gain = std::max(gain, std::abs(c[i][j][k]));
        spec[k] = std::complex<float>(c[i][j][k]);
      }
      spec[0] = std::real(spec[0]);
      spec[static_cast<std::size_t>(size / 2)] =
        std::real(spec[static_cast<std::size_t>(size / 2)]);
      fft.inverse(spec.data(), out.data());
      f.C[i][j].assign(out.begin(), out.end());
    }
  }
  f.GainDb = 20.0 * std::log10(std::max(gain, 1e-30));
  return f;
}

double betaAt(const CrosstalkCanceller::Settings& s, double f)
{
  const double outside = s.BetaOutside < 0 ? s.Beta : s.BetaOutside;
  return f >= s.BandLowHz && f <= s.BandHighHz ? s.Beta : outside;
}

enum class BinResult
{
  Exact,
  Divergent,
  Unconverged
};

/**
 * The common frame of both designs: the plant's spectra, solve(H(f), f, e^{-jwD}, C) per bin
 * (it says how the bin went), the filters back to the time domain, the bins counted.
 */
template<typename Solve>
CrosstalkCanceller::Filters designPerBin(const CrosstalkCanceller::Plant& plant,
  const CrosstalkCanceller::Settings& settings,
  const Solve& solve)
{
  checkPlant(plant);
  checkSettings(settings);
  const int n = settings.Taps;
  const int delay = settings.ModellingDelay < 0 ? n / 2 : settings.ModellingDelay;
  const Spectra s = transform(plant.Ir, n);
  const int bins = n / 2 + 1;
  std::array<std::array<std::vector<cd>, 2>, 2> c;
  for (auto& row : c)
  {
    for (auto& v : row)
    {
      v.resize(static_cast<std::size_t>(bins));
    }
  }
  int divergent = 0, unconverged = 0;
  for (int k = 0; k < bins; ++k)
  {
    const cd h[2][2] = { { s.H[0][0][k], s.H[0][1][k] }, { s.H[1][0][k], s.H[1][1][k] } };
    const cd phase = std::polar(1.0, -2 * Pi * k * delay / n);
    cd ck[2][2];
    const BinResult r = solve(h, k * plant.SampleRate / n, phase, ck);
    divergent += r == BinResult::Divergent ? 1 : 0;
    unconverged += r == BinResult::Unconverged ? 1 : 0;
    for (int i = 0; i < 2; ++i)
    {
      for (int j = 0; j < 2; ++j)
      {
        c[i][j][k] = ck[i][j];
      }
    }
  }
  CrosstalkCanceller::Filters f = finishFilters(plant, n, delay, c);
  f.DivergentBins = divergent;
  f.UnconvergedBins = unconverged;
  return f;
}
}

CrosstalkCanceller::Plant CrosstalkCanceller::plant(const HrtfLookup& lookup,
  const Geometry& g,
  int taps)
{
  if (!(g.Distance > 0.3) || !(g.SpeedOfSound > 0))
  {
    throw Error("crosstalk cancellation", "loudspeakers must be more than 0.3 m from the head");
  }
  Plant p;
  p.SampleRate = lookup.sampleRate();
  const double az[2] = { g.LeftAzimuth, g.RightAzimuth };
  // The moved head's rotation in the calibrated head frame (x front, y left, z up): yaw about
  // z, then pitch about the turned y (looking up lifts the front: -y), then roll about the
  // turned x (the top of the head towards the left shoulder: about -x).
  const double yaw = g.HeadYaw * Pi / 180, pitch = g.HeadPitch * Pi / 180,
               roll = g.HeadRoll * Pi / 180;
  const double cy = std::cos(yaw), sy = std::sin(yaw), cp = std::cos(pitch), sp = std::sin(pitch),
               cr = std::cos(roll), sr = std::sin(roll);
  const double rz[3][3] = { { cy, -sy, 0 }, { sy, cy, 0 }, { 0, 0, 1 } };
  const double ry[3][3] = { { cp, 0, -sp }, { 0, 1, 0 }, { sp, 0, cp } };
  const double rx[3][3] = { { 1, 0, 0 }, { 0, cr, sr }, { 0, -sr, cr } };
  double rzy[3][3] = {}, rot[3][3] = {};
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      for (int k = 0; k < 3; ++k)
      {
        rzy[i][j] += rz[i][k] * ry[k][j];
      }
    }
  }
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      for (int k = 0; k < 3; ++k)
      {
        rot[i][j] += rzy[i][k] * rx[k][j];
      }
    }
  }
  for (int spk = 0; spk < 2; ++spk)
  {
    // Loudspeaker relative to the moved head centre, in the calibrated head frame.
    const double a = az[spk] * Pi / 180, e = g.Elevation * Pi / 180;
    const double rel[3] = { g.Distance * std::cos(e) * std::cos(a) - g.ShiftFront,
      g.Distance * std::cos(e) * std::sin(a) - g.ShiftLeft,
      g.Distance * std::sin(e) - g.ShiftUp };
    // Into the moved head's frame: rot^T v.
    const double hx = rot[0][0] * rel[0] + rot[1][0] * rel[1] + rot[2][0] * rel[2];
    const double hy = rot[0][1] * rel[0] + rot[1][1] * rel[1] + rot[2][1] * rel[2];
    const double hz = rot[0][2] * rel[0] + rot[1][2] * rel[1] + rot[2][2] * rel[2];
    const double dist = std::sqrt(hx * hx + hy * hy + hz * hz);
    const double azimuth = std::atan2(hy, hx) * 180 / Pi;
    const double elevation = std::atan2(hz, std::hypot(hx, hy)) * 180 / Pi;
    const double extra = (dist - g.Distance) / g.SpeedOfSound * lookup.sampleRate();
    const float gain = static_cast<float>(g.Distance / dist);
    for (int ear = 0; ear < 2; ++ear)
    {
      std::vector<float> ir = lookup.response(azimuth, elevation, ear, taps, extra);
      for (float& v : ir)
      {
        v *= gain;
      }
      p.Ir[ear][spk] = std::move(ir);
    }
  }
  return p;
}

CrosstalkCanceller::Filters CrosstalkCanceller::designClosedForm(const Plant& plant,
  const Settings& settings)
{
  return designPerBin(plant,
    settings,
    [&settings](const cd h[2][2], double f, cd phase, cd c[2][2])
    {
      closedForm(h, betaAt(settings, f), phase, c);
      return BinResult::Exact;
    });
}

CrosstalkCanceller::Filters CrosstalkCanceller::designIterative(const Plant& plant,
  const Settings& settings)
{
  return designPerBin(plant,
    settings,
    [&settings](const cd h[2][2], double, cd phase, cd c[2][2])
    {
      // Seed notation: O_{ear speaker}; O_LR = right loudspeaker to left ear.
      const cd oll = h[0][0], olr = h[0][1], orl = h[1][0], orr = h[1][1];
      BinResult result = BinResult::Exact;
      if (std::abs(oll) == 0.0 || std::abs(orr) == 0.0 || std::abs(olr * orl / (oll * orr)) >= 1.0)
      {
        result = BinResult::Divergent;
      }
      else
      {
        // The iteration: every step adds the next compensation term K^i.
        const cd kk = olr * orl / (oll * orr);
        cd sum = 0.0, term = 1.0;
        int i = 0;
        for (; i < settings.MaxTerms; ++i)
        {
          sum += term;
          term *= kk;
          if (std::abs(term) < 1e-12 * std::abs(sum))
          {
            break;
          }
        }
        if (i == settings.MaxTerms)
        {
          result = BinResult::Unconverged;
        }
        else
        {
          c[0][0] = sum / oll * phase;
          c[0][1] = -olr / (oll * orr) * sum * phase;
          c[1][0] = -orl / (oll * orr) * sum * phase;
          c[1][1] = sum / orr * phase;
          return result;
        }
      }
      // |K| >= 1 or no convergence: the regularised closed form instead.
      closedForm(h, std::max(settings.Beta, 1e-12), phase, c);
      return result;
    });
}

CrosstalkCanceller::Separation CrosstalkCanceller::separation(const Plant& plant,
  const Filters& filters,
  double lowHz,
  double highHz)
{
  checkPlant(plant);
  if (filters.Taps <= 0)
  {
    throw Error("crosstalk cancellation", "no filters");
  }
  int size = 2 * filters.Taps;
  while (size < static_cast<int>(plant.Ir[0][0].size()) + filters.Taps)
  {
    size *= 2;
  }
  const Spectra h = transform(plant.Ir, size);
  const Spectra c = transform(filters.C, size);
  Separation sep;
  double sum = 0;
  int count = 0;
  sep.MinDb = 1e9;
  for (int k = 1; k < size / 2 + 1; ++k)
  {
    const double f = k * plant.SampleRate / size;
    cd st[2][2];
    for (int i = 0; i < 2; ++i)
    {
      for (int j = 0; j < 2; ++j)
      {
        st[i][j] = h.H[i][0][k] * c.H[0][j][k] + h.H[i][1][k] * c.H[1][j][k];
      }
    }
    const double l = 20 * std::log10(std::abs(st[0][0]) / std::max(std::abs(st[0][1]), 1e-30));
    const double r = 20 * std::log10(std::abs(st[1][1]) / std::max(std::abs(st[1][0]), 1e-30));
    sep.Frequency.push_back(f);
    sep.LeftDb.push_back(l);
    sep.RightDb.push_back(r);
    if (f >= lowHz && f <= highHz)
    {
      sum += l + r;
      count += 2;
      sep.MinDb = std::min({ sep.MinDb, l, r });
    }
  }
  sep.MeanDb = count ? sum / count : 0;
  if (!count)
  {
    sep.MinDb = 0;
  }
  return sep;
}
} // namespace parallax
