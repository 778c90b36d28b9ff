// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxSegmentFitter.h"

#include "pxError.h"
#include "pxMarkerTrial.h"
#include "pxUnits.h"

#include <cmath>
#include <limits>

namespace parallax
{
namespace
{
constexpr double NaN = std::numeric_limits<double>::quiet_NaN();

std::vector<std::size_t> markerIndices(const MarkerTrial& trial,
  const SegmentDefinition& def,
  const std::string& subject)
{
  std::vector<std::size_t> indices;
  for (const std::string& label : def.Markers)
  {
    const auto index = trial.markerIndex(label);
    if (!index)
    {
      throw Error(
        subject, "segment '" + def.Name + "': marker '" + label + "' is not in the trial");
    }
    indices.push_back(*index);
  }
  return indices;
}

bool isRotation(const Rotation3& r)
{
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      double s = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        s += r[3 * k + i] * r[3 * k + j];
      }
      if (std::abs(s - (i == j ? 1.0 : 0.0)) > 1e-6)
      {
        return false;
      }
    }
  }
  const double det = r[0] * (r[4] * r[8] - r[5] * r[7]) - r[1] * (r[3] * r[8] - r[5] * r[6]) +
                     r[2] * (r[3] * r[7] - r[4] * r[6]);
  return det > 0.0;
}
} // namespace

SegmentModel SegmentModel::fromStatic(const MarkerTrial& trial,
  const SegmentDefinition& def,
  const ReferenceOptions& options,
  const std::string& subject)
{
  if (!isRotation(options.R))
  {
    throw Error(subject, "segment '" + def.Name + "': R_ref is not a rotation matrix");
  }
  if (options.Frame && *options.Frame >= trial.Frames)
  {
    throw Error(subject,
      "reference frame " + std::to_string(*options.Frame) + " is out of range (the trial has " +
        std::to_string(trial.Frames) + " frames)");
  }
  const std::vector<std::size_t> indices = markerIndices(trial, def, subject);
  SegmentModel model;
  model.Definition = def;
  model.Units = trial.Units;
  for (std::size_t m = 0; m < indices.size(); ++m)
  {
    std::array<double, 3> sum{ 0, 0, 0 };
    std::size_t count = 0;
    const std::size_t first = options.Frame ? *options.Frame : 0;
    const std::size_t last = options.Frame ? *options.Frame + 1 : trial.Frames;
    for (std::size_t f = first; f < last; ++f)
    {
      if (!trial.valid(f, indices[m]))
      {
        continue;
      }
      const float* y = trial.position(f, indices[m]);
      for (int k = 0; k < 3; ++k)
      {
        sum[k] += y[k];
      }
      ++count;
    }
    if (count == 0)
    {
      throw Error(subject,
        "segment '" + def.Name + "': marker '" + def.Markers[m] +
          "' has no valid sample in the reference " +
          (options.Frame ? "frame " + std::to_string(*options.Frame) : std::string("trial")));
    }
    std::array<double, 3> d;
    for (int k = 0; k < 3; ++k)
    {
      d[k] = sum[k] / static_cast<double>(count) - options.p[k];
    }
    // R_ref^-1 = R_ref^T
    std::array<double, 3> x;
    for (int i = 0; i < 3; ++i)
    {
      x[i] = options.R[i] * d[0] + options.R[3 + i] * d[1] + options.R[6 + i] * d[2];
    }
    model.Local.push_back(x);
  }
  return model;
}

std::vector<double> SegmentTrajectory::markerRms() const
{
  std::vector<double> rms(this->Markers, NaN);
  for (std::size_t m = 0; m < this->Markers; ++m)
  {
    double sum = 0.0;
    std::size_t count = 0;
    for (std::size_t f = 0; f < this->Frames.size(); ++f)
    {
      const double d = this->MarkerResiduals[f * this->Markers + m];
      if (std::isfinite(d))
      {
        sum += d * d;
        ++count;
      }
    }
    if (count > 0)
    {
      rms[m] = std::sqrt(sum / static_cast<double>(count));
    }
  }
  return rms;
}

std::size_t SegmentTrajectory::validFrames() const
{
  std::size_t n = 0;
  for (const RigidFit& fit : this->Frames)
  {
    n += fit.Valid ? 1 : 0;
  }
  return n;
}

SegmentTrajectory fitSegment(const MarkerTrial& trial,
  const SegmentModel& model,
  const RigidFitOptions& options,
  const std::string& subject)
{
  const std::vector<std::size_t> indices = markerIndices(trial, model.Definition, subject);
  const std::size_t n = indices.size();
  double scale = 1.0;
  if (model.Units != trial.Units)
  {
    try
    {
      scale = convertLength(1.0, parseLengthUnit(model.Units), parseLengthUnit(trial.Units));
    }
    catch (const Error&)
    {
      throw Error(subject,
        "the static trial is in '" + model.Units + "' and the dynamic in '" + trial.Units +
          "'; cannot convert between them");
    }
  }
  std::vector<double> x(3 * n);
  for (std::size_t m = 0; m < n; ++m)
  {
    for (int k = 0; k < 3; ++k)
    {
      x[3 * m + k] = model.Local[m][k] * scale;
    }
  }
  const std::vector<double>& w = model.Definition.Weights;
  const double* weights = w.size() == n ? w.data() : nullptr;

  SegmentTrajectory out;
  out.Segment = model.Definition.Name;
  out.Markers = n;
  out.Frames.resize(trial.Frames);
  out.MarkerResiduals.assign(trial.Frames * n, NaN);
  std::vector<double> y(3 * n);
  for (std::size_t f = 0; f < trial.Frames; ++f)
  {
    for (std::size_t m = 0; m < n; ++m)
    {
      const float* p = trial.position(f, indices[m]);
      y[3 * m] = p[0];
      y[3 * m + 1] = p[1];
      y[3 * m + 2] = p[2];
    }
    out.Frames[f] = fitRigid(x.data(), y.data(), weights, n, options, &out.MarkerResiduals[f * n]);
  }
  return out;
}

std::vector<std::array<double, 3>> jointAngles(const SegmentTrajectory& proximal,
  const SegmentTrajectory& distal,
  const CardanSequence& sequence)
{
  if (proximal.Frames.size() != distal.Frames.size())
  {
    throw Error("joint angles",
      "segments '" + proximal.Segment + "' and '" + distal.Segment +
        "' have different numbers of frames");
  }
  std::vector<std::array<double, 3>> angles(proximal.Frames.size(), { NaN, NaN, NaN });
  for (std::size_t f = 0; f < angles.size(); ++f)
  {
    const RigidFit& a = proximal.Frames[f];
    const RigidFit& b = distal.Frames[f];
    if (a.Valid && b.Valid)
    {
      angles[f] = cardanAngles(relativeRotation(a.R, b.R), sequence);
    }
  }
  return angles;
}
} // namespace parallax
