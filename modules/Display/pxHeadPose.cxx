// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxHeadPose.h"

#include "pxError.h"

#include <cmath>
#include <sstream>
#include <vector>

namespace parallax
{
const char* eyeName(Eye eye)
{
  switch (eye)
  {
    case Eye::Left:
      return "left";
    case Eye::Right:
      return "right";
    case Eye::Centre:
      return "centre";
  }
  return "centre";
}

bool parseEye(const std::string& text, Eye& out)
{
  if (text == "left")
  {
    out = Eye::Left;
  }
  else if (text == "right")
  {
    out = Eye::Right;
  }
  else if (text == "centre" || text == "center")
  {
    out = Eye::Centre;
  }
  else
  {
    return false;
  }
  return true;
}

Transform HeadPose::orientation() const
{
  return Transform::rotation(this->Yaw, { 0, 1, 0 }) *
         Transform::rotation(this->Pitch, { 1, 0, 0 }) *
         Transform::rotation(this->Roll, { 0, 0, 1 });
}

Vec3 HeadPose::eye(Eye which, double ipd) const
{
  if (which == Eye::Centre)
  {
    return this->Position;
  }
  const double half = (which == Eye::Left ? -0.5 : 0.5) * ipd;
  const Vec3 offset = this->orientation().applyDirection({ half, 0, 0 });
  return {
    this->Position[0] + offset[0], this->Position[1] + offset[1], this->Position[2] + offset[2]
  };
}

HeadPose HeadPose::parse(const std::string& text)
{
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
  {
    try
    {
      std::size_t used = 0;
      const double v = std::stod(item, &used);
      if (used != item.size() || !std::isfinite(v))
      {
        throw std::invalid_argument(item);
      }
      values.push_back(v);
    }
    catch (const std::exception&)
    {
      throw Error("--head", "'" + item + "' is not a number (expected x,y,z[,yaw,pitch,roll])");
    }
  }
  if (values.size() != 3 && values.size() != 6)
  {
    throw Error("--head",
      "expected 3 or 6 numbers: x,y,z[,yaw,pitch,roll] (got " + std::to_string(values.size()) +
        ")");
  }
  HeadPose pose;
  pose.Position = { values[0], values[1], values[2] };
  if (values.size() == 6)
  {
    pose.Yaw = values[3];
    pose.Pitch = values[4];
    pose.Roll = values[5];
  }
  return pose;
}
} // namespace parallax
