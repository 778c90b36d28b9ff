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
