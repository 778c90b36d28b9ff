// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxGapFilling.h"

#include "pxError.h"
#include "pxMarkerTrial.h"
#include "pxSegmentFitter.h"
#include "pxUnits.h"

#include <cmath>

namespace parallax
{
namespace
{
void markFilled(MarkerTrial& trial, std::size_t frame, std::size_t marker)
{
  const std::size_t n = trial.markerCount();
  if (trial.Filled.size() != trial.Frames * n)
  {
    trial.Filled.assign(trial.Frames * n, 0);
  }
  trial.Filled[frame * n + marker] = 1;
  if (trial.Residuals.size() == trial.Frames * n)
  {
    trial.Residuals[frame * n + marker] = 0.0f;
  }
}

/**
 * Second derivatives of the natural cubic spline through (t_i, v_i) (Thomas algorithm on the
 * tridiagonal system, M_0 = M_{n-1} = 0).
 */
std::vector<double> naturalSplineMoments(const std::vector<double>& t, const std::vector<double>& v)
{
  const std::size_t n = t.size();
  std::vector<double> m(n, 0.0);
  if (n < 3)
  {
    return m;
  }
  std::vector<double> diag(n, 0.0), upper(n, 0.0), rhs(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i)
  {
    const double h0 = t[i] - t[i - 1];
    const double h1 = t[i + 1] - t[i];
    diag[i] = 2.0 * (h0 + h1);
    upper[i] = h1;
    rhs[i] = 6.0 * ((v[i + 1] - v[i]) / h1 - (v[i] - v[i - 1]) / h0);
  }
  // Forward elimination over rows 1..n-2 (lower coefficient of row i is h_{i-1}).
  for (std::size_t i = 2; i + 1 < n; ++i)
  {
    const double lower = t[i] - t[i - 1];
    const double factor = lower / diag[i - 1];
    diag[i] -= factor * upper[i - 1];
    rhs[i] -= factor * rhs[i - 1];
  }
  for (std::size_t i = n - 2; i >= 1; --i)
  {
    m[i] = (rhs[i] - (i + 2 < n ? upper[i] * m[i + 1] : 0.0)) / diag[i];
  }
  return m;
}

double evaluateSpline(const std::vector<double>& t,
  const std::vector<double>& v,
  const std::vector<double>& m,
  std::size_t interval,
  double x)
{
  const std::size_t i = interval;
  const double h = t[i + 1] - t[i];
  const double a = (t[i + 1] - x) / h;
  const double b = (x - t[i]) / h;
  return a * v[i] + b * v[i + 1] +
         ((a * a * a - a) * m[i] + (b * b * b - b) * m[i + 1]) * h * h / 6.0;
}
} // namespace

std::size_t fillGapsRigid(MarkerTrial& trial,
  const SegmentModel& model,
  const RigidFitOptions& options,
  const std::string& subject)
{
  const SegmentTrajectory fits = fitSegment(trial, model, options, subject);
  std::vector<std::size_t> indices;
  for (const std::string& label : model.Definition.Markers)
  {
    indices.push_back(*trial.markerIndex(label)); // fitSegment checked them
  }
  double scale = 1.0;
  if (model.Units != trial.Units)
  {
    scale = convertLength(1.0, parseLengthUnit(model.Units), parseLengthUnit(trial.Units));
  }
  std::size_t filled = 0;
  for (std::size_t f = 0; f < trial.Frames; ++f)
  {
    const RigidFit& fit = fits.Frames[f];
    if (!fit.Valid || fit.Degenerate)
    {
      continue;
    }
    for (std::size_t m = 0; m < indices.size(); ++m)
    {
      if (trial.valid(f, indices[m]))
      {
        continue;
      }
      const auto& x = model.Local[m];
      float* y = trial.position(f, indices[m]);
      for (int i = 0; i < 3; ++i)
      {
        y[i] = static_cast<float>(fit.R[3 * i] * x[0] * scale + fit.R[3 * i + 1] * x[1] * scale +
                                  fit.R[3 * i + 2] * x[2] * scale + fit.p[i]);
      }
      markFilled(trial, f, indices[m]);
      ++filled;
    }
  }
  return filled;
}

std::size_t fillGapsSpline(MarkerTrial& trial,
  std::size_t maxGap,
  const std::vector<std::string>& labels,
  const std::string& subject)
{
  std::vector<std::size_t> markers;
  if (labels.empty())
  {
    for (std::size_t m = 0; m < trial.markerCount(); ++m)
    {
      markers.push_back(m);
    }
  }
  for (const std::string& label : labels)
  {
    const auto index = trial.markerIndex(label);
    if (!index)
    {
      throw Error(subject, "gap filling: marker '" + label + "' is not in the trial");
    }
    markers.push_back(*index);
  }
  std::size_t filled = 0;
  for (std::size_t marker : markers)
  {
    std::size_t f = 0;
    while (f < trial.Frames)
    {
      // One run of valid samples joined by gaps of at most maxGap frames.
      while (f < trial.Frames && !trial.valid(f, marker))
      {
        ++f;
      }
      if (f >= trial.Frames)
      {
        break;
      }
      std::vector<double> t;
      std::vector<double> v[3];
      std::size_t last = f;
      bool hasGap = false;
      while (f < trial.Frames)
      {
        if (trial.valid(f, marker))
        {
          if (f > last + 1)
          {
            hasGap = true;
          }
          t.push_back(static_cast<double>(f));
          const float* p = trial.position(f, marker);
          for (int k = 0; k < 3; ++k)
          {
            v[k].push_back(p[k]);
          }
          last = f;
          ++f;
        }
        else if (f - last > maxGap)
        {
          break;
        }
        else
        {
          ++f;
        }
      }
      if (!hasGap)
      {
        continue;
      }
      std::vector<double> moments[3];
      for (int k = 0; k < 3; ++k)
      {
        moments[k] = naturalSplineMoments(t, v[k]);
      }
      for (std::size_t i = 0; i + 1 < t.size(); ++i)
      {
        const auto a = static_cast<std::size_t>(t[i]);
        const auto b = static_cast<std::size_t>(t[i + 1]);
        for (std::size_t g = a + 1; g < b; ++g)
        {
          float* p = trial.position(g, marker);
          for (int k = 0; k < 3; ++k)
          {
            p[k] =
              static_cast<float>(evaluateSpline(t, v[k], moments[k], i, static_cast<double>(g)));
          }
          markFilled(trial, g, marker);
          ++filled;
        }
      }
    }
  }
  return filled;
}
} // namespace parallax
