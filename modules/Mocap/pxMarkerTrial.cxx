// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxMarkerTrial.h"

#include <cmath>
#include <limits>

namespace parallax
{
void MarkerTrial::resize(std::size_t frames, std::size_t markers)
{
  this->Frames = frames;
  if (this->Labels.size() != markers)
  {
    this->Labels.resize(markers);
  }
  this->Descriptions.resize(markers);
  this->Positions.assign(frames * markers * 3, std::numeric_limits<float>::quiet_NaN());
  this->Residuals.assign(frames * markers, -1.0f);
  this->Filled.clear();
}

bool MarkerTrial::valid(std::size_t frame, std::size_t marker) const
{
  const float* p = this->position(frame, marker);
  return !std::isnan(p[0]) && !std::isnan(p[1]) && !std::isnan(p[2]);
}

std::optional<std::size_t> MarkerTrial::markerIndex(const std::string& label) const
{
  for (std::size_t i = 0; i < this->Labels.size(); ++i)
  {
    if (this->Labels[i] == label)
    {
      return i;
    }
  }
  return std::nullopt;
}
} // namespace parallax

#include "pxBvhFile.h"
#include "pxC3DFile.h"
#include "pxError.h"
#include "pxMarkerCsv.h"
#include "pxTrcFile.h"

#include <algorithm>
#include <cctype>

namespace parallax
{
namespace
{
std::string lowerExtension(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return {};
  }
  std::string ext = path.substr(dot);
  std::transform(ext.begin(),
    ext.end(),
    ext.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}
} // namespace

MarkerTrial readMarkerTrial(const std::string& path, std::vector<std::string>* warnings)
{
  const std::string ext = lowerExtension(path);
  if (ext == ".c3d")
  {
    C3DReadOptions options;
    options.ReadAnalog = false;
    C3DFile file = readC3D(path, options);
    if (warnings)
    {
      warnings->insert(warnings->end(), file.Warnings.begin(), file.Warnings.end());
    }
    return std::move(file.Points);
  }
  if (ext == ".trc")
  {
    return readTrc(path, warnings);
  }
  if (ext == ".csv")
  {
    return readMarkerCsv(path, warnings);
  }
  if (ext == ".bvh")
  {
    return readBvh(path).jointTrial();
  }
  throw Error(
    path, "unsupported motion-capture file type '" + ext + "' (expected .c3d, .trc, .csv or .bvh)");
}
} // namespace parallax
