// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxHeadTrial.h"

#include "pxError.h"

#if VTK_MODULE_ENABLE_Parallax_Kinematics
#include "pxMarkerTrial.h"
#include "pxSegmentDefinition.h"
#include "pxSegmentFitter.h"
#endif

#include <algorithm>
#include <cmath>
#include <fstream>

namespace parallax
{
namespace
{
bool exists(const std::string& path)
{
  std::ifstream in(path);
  return static_cast<bool>(in);
}
}

void HeadTrial::parseSegmentArgument(const std::string& argument, Options& options)
{
  const std::string prefix = "markers ";
  if (argument.rfind(prefix, 0) == 0 || argument.rfind("markers=", 0) == 0)
  {
    options.Markers.clear();
    options.SegmentFile.clear();
    std::string list = argument.substr(prefix.size());
    std::size_t start = 0;
    while (start <= list.size())
    {
      const std::size_t comma = std::min(list.find(',', start), list.size());
      std::string name = list.substr(start, comma - start);
      name.erase(0, name.find_first_not_of(" \t"));
      name.erase(name.find_last_not_of(" \t") + 1);
      if (name.empty())
      {
        throw Error("--head-segment", "empty marker name in '" + argument + "'");
      }
      options.Markers.push_back(name);
      start = comma + 1;
    }
    if (options.Markers.size() < 3)
    {
      throw Error("--head-segment",
        "a segment needs at least 3 markers, got " + std::to_string(options.Markers.size()) +
          " in '" + argument + "'");
    }
    return;
  }
  options.Markers.clear();
  if (exists(argument))
  {
    options.SegmentFile = argument;
    return;
  }
  const auto colon = argument.rfind(':');
  if (colon != std::string::npos && colon > 0 && exists(argument.substr(0, colon)))
  {
    options.SegmentFile = argument.substr(0, colon);
    options.Segment = argument.substr(colon + 1);
    return;
  }
  throw Error(argument,
    "is neither \"markers A,B,C[,...]\" nor a segment-definition file (FILE or FILE:SEGMENT) "
    "that exists");
}

#if VTK_MODULE_ENABLE_Parallax_Kinematics
bool HeadTrial::available()
{
  return true;
}

namespace
{
double unitScale(const std::string& units, const std::string& path)
{
  if (units == "mm")
  {
    return 0.001;
  }
  if (units == "cm")
  {
    return 0.01;
  }
  if (units == "m")
  {
    return 1.0;
  }
  throw Error(path, "unknown length unit '" + units + "': give the scale to metres");
}

Vec3 cross(const Vec3& a, const Vec3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}

Vec3 unit(const Vec3& v, const std::string& path)
{
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (!(n > 1e-12))
  {
    throw Error(path, "the head markers do not span a frame at the reference (coincident)");
  }
  return { v[0] / n, v[1] / n, v[2] / n };
}
}

HeadTrial::Result HeadTrial::fit(const std::string& trialPath, const Options& options)
{
  if (options.Up != "y" && options.Up != "z")
  {
    throw Error(trialPath, "the lab's up axis must be \"y\" or \"z\", got '" + options.Up + "'");
  }
  if (options.Scale < 0 || !std::isfinite(options.Scale))
  {
    throw Error(trialPath, "the unit scale must be positive");
  }
  SegmentDefinition def;
  if (!options.Markers.empty())
  {
    def.Name = "head";
    def.Markers = options.Markers;
    def.Weights.assign(def.Markers.size(), 1.0);
  }
  else if (!options.SegmentFile.empty())
  {
    const SegmentSet set = SegmentSet::read(options.SegmentFile);
    const SegmentDefinition* found = nullptr;
    if (!options.Segment.empty())
    {
      found = set.find(options.Segment);
    }
    else if (set.Segments.size() == 1)
    {
      found = &set.Segments.front();
    }
    else
    {
      found = set.find("head");
    }
    if (!found)
    {
      throw Error(options.SegmentFile,
        options.Segment.empty()
          ? std::string("has several segments and none named \"head\": name the head segment")
          : "has no segment '" + options.Segment + "'");
    }
    def = *found;
    if (def.Weights.size() != def.Markers.size())
    {
      def.Weights.assign(def.Markers.size(), 1.0);
    }
  }
  else
  {
    throw Error(trialPath, "name the head segment's markers or a segment-definition file");
  }
  if (def.Markers.size() < 3)
  {
    throw Error(trialPath, "the head segment needs at least 3 markers");
  }

  const MarkerTrial trial = readMarkerTrial(trialPath);
  std::vector<std::size_t> index;
  for (const std::string& m : def.Markers)
  {
    const auto i = trial.markerIndex(m);
    if (!i)
    {
      throw Error(trialPath, "has no marker '" + m + "' of the head segment");
    }
    index.push_back(*i);
  }
  SegmentModel model;
  if (!options.StaticTrial.empty())
  {
    const MarkerTrial reference = readMarkerTrial(options.StaticTrial);
    model = SegmentModel::fromStatic(reference, def, {}, options.StaticTrial);
  }
  else
  {
    ReferenceOptions ref;
    for (std::size_t f = 0; f < trial.Frames && !ref.Frame; ++f)
    {
      bool all = true;
      for (std::size_t i : index)
      {
        all = all && trial.valid(f, i);
      }
      if (all)
      {
        ref.Frame = f;
      }
    }
    if (!ref.Frame)
    {
      throw Error(trialPath, "has no frame where every head marker is valid (the reference)");
    }
    model = SegmentModel::fromStatic(trial, def, ref, trialPath);
  }
  const SegmentTrajectory traj = fitSegment(trial, model, {}, trialPath);

  // Lab (trial units) to scene metres. The fit works in the dynamic trial's unit.
  const double scale = options.Scale > 0 ? options.Scale : unitScale(trial.Units, trialPath);
  std::array<double, 16> l{};
  if (options.Up == "z")
  {
    l = { scale, 0, 0, 0, 0, 0, scale, 0, 0, -scale, 0, 0, 0, 0, 0, 1 };
  }
  else
  {
    l = { scale, 0, 0, 0, 0, scale, 0, 0, 0, 0, scale, 0, 0, 0, 0, 1 };
  }
  const Transform labToScene(l);
  const Transform sceneToLab = labToScene.inverse();
  // The model's markers in the dynamic trial's unit (fitSegment converts the same way).
  double modelToTrial = 1.0;
  if (model.Units != trial.Units)
  {
    modelToTrial = unitScale(model.Units, options.StaticTrial) / unitScale(trial.Units, trialPath);
  }
  Vec3 centre{ 0, 0, 0 };
  for (const auto& x : model.Local)
  {
    for (int c = 0; c < 3; ++c)
    {
      centre[c] += x[c] * modelToTrial / static_cast<double>(model.Local.size());
    }
  }
  if (options.Centre)
  {
    centre = *options.Centre;
  }
  Result result;
  result.Units = trial.Units;
  result.Segment = def.Name;
  result.Frames = trial.Frames;
  // The head's scene orientation at the reference.
  Transform orientation = Transform::rotation(options.FacingYaw, { 0, 1, 0 });
  const char* pig[4] = { "LFHD", "RFHD", "LBHD", "RBHD" };
  std::array<int, 4> at{ { -1, -1, -1, -1 } };
  for (int k = 0; k < 4; ++k)
  {
    const auto it = std::find(def.Markers.begin(), def.Markers.end(), pig[k]);
    at[k] = it == def.Markers.end() ? -1 : static_cast<int>(it - def.Markers.begin());
  }
  if (std::all_of(at.begin(), at.end(), [](int i) { return i >= 0; }))
  {
    auto m = [&](int k, int c)
    { return model.Local[static_cast<std::size_t>(at[k])][c] * modelToTrial; };
    Vec3 forward{}, right{};
    for (int c = 0; c < 3; ++c)
    {
      forward[c] = 0.5 * (m(0, c) + m(1, c) - m(2, c) - m(3, c));
      right[c] = 0.5 * (m(1, c) + m(3, c) - m(0, c) - m(2, c));
    }
    const Vec3 f = unit(labToScene.applyDirection(forward), trialPath);
    const Vec3 z{ -f[0], -f[1], -f[2] };
    const Vec3 y = unit(cross(z, labToScene.applyDirection(right)), trialPath);
    const Vec3 x = cross(y, z);
    std::array<double, 16> r{};
    for (int i = 0; i < 3; ++i)
    {
      r[static_cast<std::size_t>(4 * i + 0)] = x[static_cast<std::size_t>(i)];
      r[static_cast<std::size_t>(4 * i + 1)] = y[static_cast<std::size_t>(i)];
      r[static_cast<std::size_t>(4 * i + 2)] = z[static_cast<std::size_t>(i)];
    }
    r[15] = 1;
    orientation = Transform(r);
    result.OrientationFromMarkers = true;
  }
  const Transform headRef = Transform::translation(labToScene.applyPoint(centre)) * orientation;

  double rms = 0;
  for (std::size_t f = 0; f < traj.Frames.size(); ++f)
  {
    const RigidFit& fit = traj.Frames[f];
    if (!fit.Valid)
    {
      continue;
    }
    std::array<double, 16> t{};
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        t[static_cast<std::size_t>(4 * i + j)] = fit.R[static_cast<std::size_t>(3 * i + j)];
      }
      t[static_cast<std::size_t>(4 * i + 3)] = fit.p[static_cast<std::size_t>(i)];
    }
    t[15] = 1;
    const Transform head = labToScene * Transform(t) * sceneToLab * headRef;
    HeadKeyframe k;
    k.Time = trial.time(f) + options.TimeOffset;
    const Vec3 p = head.applyPoint({ 0, 0, 0 });
    for (int c = 0; c < 3; ++c)
    {
      k.Position[c] = p[c] + options.Offset[c];
    }
    HeadKeyframe::angles(head, k.Yaw, k.Pitch, k.Roll);
    if (!result.Keyframes.empty())
    {
      // Unwrap so that interpolation takes the short way.
      k.Yaw += 360.0 * std::round((result.Keyframes.back().Yaw - k.Yaw) / 360.0);
      k.Roll += 360.0 * std::round((result.Keyframes.back().Roll - k.Roll) / 360.0);
    }
    result.Keyframes.push_back(k);
    rms += fit.Rms;
  }
  result.Fitted = result.Keyframes.size();
  if (result.Keyframes.empty())
  {
    throw Error(trialPath, "the head segment could not be fitted in any frame");
  }
  result.MeanRms = rms / static_cast<double>(result.Fitted);
  return result;
}
#else
bool HeadTrial::available()
{
  return false;
}

HeadTrial::Result HeadTrial::fit(const std::string& trialPath, const Options&)
{
  throw Error(trialPath,
    "head trajectories from motion-capture trials need the Kinematics module, which this "
    "build of Parallax does not have");
}
#endif
} // namespace parallax
