// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxHrtfAnalysis.h"

#include "pxAlignedVector.h"
#include "pxError.h"
#include "pxFft.h"
#include "pxHrtfSet.h"

#include <algorithm>
#include <cmath>

namespace parallax
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

// One biquad section (transposed direct form II), coefficients from the bilinear transform.
struct Biquad
{
  double b0, b1, b2, a1, a2;
  double z1 = 0, z2 = 0;
  double step(double x)
  {
    const double y = b0 * x + z1;
    z1 = b1 * x - a1 * y + z2;
    z2 = b2 * x - a2 * y;
    return y;
  }
};

Biquad lowPass(double fc, double fs, double q)
{
  const double w = 2 * Pi * fc / fs;
  const double alpha = std::sin(w) / (2 * q);
  const double c = std::cos(w);
  const double a0 = 1 + alpha;
  Biquad b{};
  b.b0 = (1 - c) / 2 / a0;
  b.b1 = (1 - c) / a0;
  b.b2 = (1 - c) / 2 / a0;
  b.a1 = -2 * c / a0;
  b.a2 = (1 - alpha) / a0;
  return b;
}

// 4th-order Butterworth low-pass (two sections, Q = 0.5412 and 1.3066), applied causally;
// the same filter on both ears leaves their time difference unchanged. The output is longer
// than the input by the filter's settling time.
std::vector<double> butterworth4(const float* x, int n, double fc, double fs)
{
  Biquad s1 = lowPass(fc, fs, 0.54119610);
  Biquad s2 = lowPass(fc, fs, 1.30656296);
  const int tail = static_cast<int>(std::ceil(8.0 * fs / fc));
  std::vector<double> y(static_cast<std::size_t>(n + tail));
  for (int i = 0; i < n + tail; ++i)
  {
    y[i] = s2.step(s1.step(i < n ? x[i] : 0.0));
  }
  return y;
}

void checkSignal(int n, double fs)
{
  if (n <= 0 || !(fs > 0))
  {
    throw Error("ITD/ILD", "need a non-empty signal and a positive sample rate");
  }
}
}

double HrtfAnalysis::itdCrossCorrelation(const float* left,
  const float* right,
  int n,
  double sampleRate,
  double cutoffHz,
  double maxLag)
{
  checkSignal(n, sampleRate);
  const std::vector<double> l = butterworth4(left, n, cutoffHz, sampleRate);
  const std::vector<double> r = butterworth4(right, n, cutoffHz, sampleRate);
  const int len = static_cast<int>(l.size());
  const int lags = std::max(1, static_cast<int>(std::ceil(maxLag * sampleRate)));
  // c(k) = sum l[i] r[i + k]: the right signal lags the left by k samples at the maximum.
  auto corr = [&](int k)
  {
    double s = 0;
    const int i0 = std::max(0, -k);
    const int i1 = std::min(len, len - k);
    for (int i = i0; i < i1; ++i)
    {
      s += l[i] * r[i + k];
    }
    return s;
  };
  std::vector<double> c(static_cast<std::size_t>(2 * lags + 1));
  int best = 0;
  for (int k = -lags; k <= lags; ++k)
  {
    c[k + lags] = corr(k);
    if (c[k + lags] > c[best])
    {
      best = k + lags;
    }
  }
  double frac = 0;
  if (best > 0 && best < 2 * lags)
  {
    const double ym = c[best - 1], y0 = c[best], yp = c[best + 1];
    const double den = ym - 2 * y0 + yp;
    if (den < 0)
    {
      frac = 0.5 * (ym - yp) / den;
    }
  }
  return (best - lags + frac) / sampleRate;
}

double HrtfAnalysis::onset(const float* x, int n, double thresholdDb)
{
  double peak = 0;
  for (int i = 0; i < n; ++i)
  {
    peak = std::max(peak, static_cast<double>(std::fabs(x[i])));
  }
  if (!(peak > 0))
  {
    throw Error("ITD", "the impulse response is silent");
  }
  const double level = peak * std::pow(10.0, thresholdDb / 20.0);
  for (int i = 0; i < n; ++i)
  {
    const double a = std::fabs(x[i]);
    if (a >= level)
    {
      if (i == 0)
      {
        return 0;
      }
      const double prev = std::fabs(x[i - 1]);
      return (i - 1) + (level - prev) / std::max(a - prev, 1e-30);
    }
  }
  return 0;
}

double HrtfAnalysis::itdOnset(const float* left,
  const float* right,
  int n,
  double sampleRate,
  double thresholdDb)
{
  checkSignal(n, sampleRate);
  return (onset(right, n, thresholdDb) - onset(left, n, thresholdDb)) / sampleRate;
}

std::vector<double> HrtfAnalysis::octaveCentres()
{
  return { 125, 250, 500, 1000, 2000, 4000, 8000, 16000 };
}

std::vector<double> HrtfAnalysis::ildOctaveBands(const float* left,
  const float* right,
  int n,
  double sampleRate,
  const std::vector<double>& centres)
{
  checkSignal(n, sampleRate);
  // Zero-pad to at least 4096 points so even the 125 Hz band spans several bins.
  int size = 4096;
  while (size < n)
  {
    size *= 2;
  }
  RealFft fft(size);
  AlignedFloats buffer(static_cast<std::size_t>(size), 0.0f);
  AlignedComplex sl(static_cast<std::size_t>(fft.bins())), sr(sl.size());
  std::copy(left, left + n, buffer.begin());
  fft.forward(buffer.data(), sl.data());
  std::fill(buffer.begin(), buffer.end(), 0.0f);
  std::copy(right, right + n, buffer.begin());
  fft.forward(buffer.data(), sr.data());
  std::vector<double> ild;
  for (double fc : centres)
  {
    const double lo = fc / std::sqrt(2.0), hi = std::min(fc * std::sqrt(2.0), sampleRate / 2);
    double el = 0, er = 0;
    for (int k = 0; k < fft.bins(); ++k)
    {
      const double f = k * sampleRate / size;
      if (f >= lo && f < hi)
      {
        el += std::norm(sl[k]);
        er += std::norm(sr[k]);
      }
    }
    ild.push_back(el > 0 && er > 0 ? 10.0 * std::log10(el / er) : 0.0);
  }
  return ild;
}

double HrtfAnalysis::woodworthItd(double azimuthDeg,
  double elevationDeg,
  double radius,
  double speedOfSound)
{
  const double s = std::sin(azimuthDeg * Pi / 180.0) * std::cos(elevationDeg * Pi / 180.0);
  const double theta = std::asin(std::clamp(s, -1.0, 1.0));
  return radius / speedOfSound * (theta + std::sin(theta));
}

HrtfAnalysis::Result HrtfAnalysis::analyze(const HrtfSet& set)
{
  Result r;
  r.Centres = octaveCentres();
  const int n = set.taps();
  for (int i = 0; i < set.size(); ++i)
  {
    const float* l = set.ir(i, 0);
    const float* rr = set.ir(i, 1);
    r.ItdCrossCorrelation.push_back(itdCrossCorrelation(l, rr, n, set.sampleRate()));
    r.ItdOnset.push_back(itdOnset(l, rr, n, set.sampleRate()));
    r.Ild.push_back(ildOctaveBands(l, rr, n, set.sampleRate(), r.Centres));
  }
  return r;
}

double HrtfAnalysis::Result::maxAbsItdCrossCorrelation() const
{
  double m = 0;
  for (double v : this->ItdCrossCorrelation)
  {
    m = std::max(m, std::fabs(v));
  }
  return m;
}

double HrtfAnalysis::Result::maxAbsItdOnset() const
{
  double m = 0;
  for (double v : this->ItdOnset)
  {
    m = std::max(m, std::fabs(v));
  }
  return m;
}

std::vector<double> HrtfAnalysis::Result::maxAbsIld() const
{
  std::vector<double> m(this->Centres.size(), 0.0);
  for (const auto& row : this->Ild)
  {
    for (std::size_t b = 0; b < row.size() && b < m.size(); ++b)
    {
      m[b] = std::max(m[b], std::fabs(row[b]));
    }
  }
  return m;
}
} // namespace parallax
