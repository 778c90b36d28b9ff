// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxMarkerTracker.h"

#include "pxError.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace parallax
{
namespace
{
using Vec3 = std::array<double, 3>;

struct Track
{
  std::vector<std::pair<std::size_t, Vec3>> Points;         // frame, position
  std::vector<std::pair<std::size_t, std::size_t>> Sources; // frame, input point index
  bool Open = true;

  Vec3 predict(std::size_t frame, bool withVelocity) const
  {
    const auto& [f1, p1] = this->Points.back();
    if (!withVelocity || this->Points.size() < 2)
    {
      return p1;
    }
    const auto& [f0, p0] = this->Points[this->Points.size() - 2];
    const double dt = static_cast<double>(frame - f1) / static_cast<double>(f1 - f0);
    return {
      p1[0] + (p1[0] - p0[0]) * dt, p1[1] + (p1[1] - p0[1]) * dt, p1[2] + (p1[2] - p0[2]) * dt
    };
  }
};

double distance(const Vec3& a, const Vec3& b)
{
  return std::sqrt(
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

bool finite(const Vec3& p)
{
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}
} // namespace

TrackingResult trackMarkers(const std::vector<std::vector<std::array<double, 3>>>& points,
  const TrackingOptions& options,
  const std::vector<ReferenceMarker>& reference)
{
  if (!(options.MaxDistance > 0.0) || !std::isfinite(options.MaxDistance))
  {
    throw Error("tracking", "the largest distance from the prediction must be positive");
  }
  if (options.MaxGap < 0)
  {
    throw Error("tracking", "the largest gap must not be negative");
  }
  if (options.MinFrames < 1)
  {
    throw Error("tracking", "the shortest track must have at least 1 frame");
  }
  if (!(options.Rate > 0.0) || !std::isfinite(options.Rate))
  {
    throw Error("tracking", "the frame rate must be positive");
  }
  std::vector<Track> tracks;
  const auto gap = static_cast<std::size_t>(options.MaxGap);
  for (std::size_t f = 0; f < points.size(); ++f)
  {
    for (Track& t : tracks)
    {
      t.Open = t.Open && f - t.Points.back().first <= gap + 1;
    }
    std::vector<std::tuple<double, std::size_t, std::size_t>> pairs; // distance, track, point
    for (std::size_t t = 0; t < tracks.size(); ++t)
    {
      if (!tracks[t].Open)
      {
        continue;
      }
      const Vec3 predicted = tracks[t].predict(f, options.Predict);
      for (std::size_t p = 0; p < points[f].size(); ++p)
      {
        const double d = distance(predicted, points[f][p]);
        if (d <= options.MaxDistance)
        {
          pairs.emplace_back(d, t, p);
        }
      }
    }
    std::sort(pairs.begin(), pairs.end());
    std::vector<bool> trackUsed(tracks.size(), false);
    std::vector<bool> pointUsed(points[f].size(), false);
    for (const auto& [d, t, p] : pairs)
    {
      if (trackUsed[t] || pointUsed[p])
      {
        continue;
      }
      trackUsed[t] = true;
      pointUsed[p] = true;
      tracks[t].Points.emplace_back(f, points[f][p]);
      tracks[t].Sources.emplace_back(f, p);
    }
    for (std::size_t p = 0; p < points[f].size(); ++p)
    {
      if (!pointUsed[p] && finite(points[f][p]))
      {
        Track t;
        t.Points.emplace_back(f, points[f][p]);
        t.Sources.emplace_back(f, p);
        tracks.push_back(std::move(t));
      }
    }
  }

  TrackingResult result;
  std::vector<const Track*> kept;
  for (const Track& t : tracks)
  {
    if (t.Points.size() >= static_cast<std::size_t>(options.MinFrames))
    {
      kept.push_back(&t);
    }
    else
    {
      ++result.DroppedTracks;
      result.DroppedPoints += t.Points.size();
    }
  }
  // Labels: the reference markers nearest to the tracks' first points, each used once.
  std::vector<int> labelOf(kept.size(), -1);
  {
    std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
    for (std::size_t t = 0; t < kept.size(); ++t)
    {
      for (std::size_t r = 0; r < reference.size(); ++r)
      {
        const double d = distance(kept[t]->Points.front().second, reference[r].Position);
        if (d <= options.MaxDistance)
        {
          pairs.emplace_back(d, t, r);
        }
      }
    }
    std::sort(pairs.begin(), pairs.end());
    std::vector<bool> referenceUsed(reference.size(), false);
    for (const auto& [d, t, r] : pairs)
    {
      if (labelOf[t] < 0 && !referenceUsed[r])
      {
        labelOf[t] = static_cast<int>(r);
        referenceUsed[r] = true;
      }
    }
  }
  // Marker order: labelled tracks in the reference's order, then the others as they started.
  std::vector<std::size_t> order(kept.size());
  for (std::size_t t = 0; t < kept.size(); ++t)
  {
    order[t] = t;
  }
  std::stable_sort(order.begin(),
    order.end(),
    [&](std::size_t a, std::size_t b)
    {
      const int la = labelOf[a] < 0 ? std::numeric_limits<int>::max() : labelOf[a];
      const int lb = labelOf[b] < 0 ? std::numeric_limits<int>::max() : labelOf[b];
      return la < lb;
    });
  MarkerTrial& trial = result.Trial;
  trial.Rate = options.Rate;
  trial.FirstFrame = options.FirstFrame;
  trial.Units = options.Units;
  std::vector<std::string> labels;
  std::size_t unlabelled = 0;
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    const int r = labelOf[order[i]];
    if (r >= 0)
    {
      labels.push_back(reference[static_cast<std::size_t>(r)].Label);
      ++result.LabelledTracks;
    }
    else
    {
      labels.push_back((reference.empty() ? "T" : "U") + std::to_string(++unlabelled));
    }
  }
  trial.Labels = labels;
  trial.Descriptions.assign(labels.size(), std::string());
  trial.resize(points.size(), labels.size());
  result.Assignment.resize(points.size());
  for (std::size_t f = 0; f < points.size(); ++f)
  {
    result.Assignment[f].assign(points[f].size(), -1);
  }
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    const Track& t = *kept[order[i]];
    result.FirstFrames.push_back(t.Points.front().first);
    result.Lengths.push_back(t.Points.size());
    for (std::size_t k = 0; k < t.Points.size(); ++k)
    {
      float* p = trial.position(t.Points[k].first, i);
      for (int c = 0; c < 3; ++c)
      {
        p[c] = static_cast<float>(t.Points[k].second[static_cast<std::size_t>(c)]);
      }
      trial.Residuals[t.Points[k].first * order.size() + i] = 0.0f;
      result.Assignment[t.Sources[k].first][t.Sources[k].second] = static_cast<int>(i);
    }
  }
  return result;
}

std::vector<ReferenceMarker> referenceMarkers(const MarkerTrial& trial)
{
  std::vector<ReferenceMarker> out;
  for (std::size_t m = 0; m < trial.markerCount(); ++m)
  {
    for (std::size_t f = 0; f < trial.Frames; ++f)
    {
      if (trial.valid(f, m))
      {
        const float* p = trial.position(f, m);
        out.push_back({ trial.Labels[m], { p[0], p[1], p[2] } });
        break;
      }
    }
  }
  return out;
}
} // namespace parallax
