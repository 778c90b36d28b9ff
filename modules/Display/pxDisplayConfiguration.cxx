// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxDisplayConfiguration.h"

#include "pxError.h"
#include "pxResources.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace parallax
{
namespace
{
using json = nlohmann::json;

struct Checker
{
  std::string Source;

  [[noreturn]] void fail(const std::string& pointer, const std::string& what) const
  {
    throw Error(this->Source, "at " + (pointer.empty() ? std::string("/") : pointer) + ": " + what);
  }

  void keys(const json& j,
    const std::string& p,
    const std::set<std::string>& allowed,
    const std::set<std::string>& required) const
  {
    if (!j.is_object())
    {
      this->fail(p, "must be an object");
    }
    for (auto it = j.begin(); it != j.end(); ++it)
    {
      if (!allowed.count(it.key()))
      {
        this->fail(p + "/" + it.key(), "unknown key");
      }
    }
    for (const auto& k : required)
    {
      if (!j.contains(k))
      {
        this->fail(p + "/" + k, "missing");
      }
    }
  }

  double number(const json& v, const std::string& p) const
  {
    if (!v.is_number())
    {
      this->fail(p, "must be a number");
    }
    const double d = v.get<double>();
    if (!std::isfinite(d))
    {
      this->fail(p, "must be finite");
    }
    return d;
  }

  Vec3 vec3(const json& v, const std::string& p) const
  {
    if (!v.is_array() || v.size() != 3)
    {
      this->fail(p, "must be [x, y, z] in metres");
    }
    return {
      this->number(v[0], p + "/0"), this->number(v[1], p + "/1"), this->number(v[2], p + "/2")
    };
  }
};

double length(const Vec3& a)
{
  return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}
} // namespace

DisplayConfiguration DisplayConfiguration::parse(const std::string& text, const std::string& source)
{
  json root;
  try
  {
    root = json::parse(text);
  }
  catch (const json::parse_error& e)
  {
    std::string what = e.what();
    const auto close = what.find("] ");
    throw Error(
      source, "not valid JSON: " + (close == std::string::npos ? what : what.substr(close + 2)));
  }
  const Checker c{ source };
  c.keys(root,
    "",
    { "name", "description", "ipd", "near", "far", "stereo", "screens" },
    { "name", "screens" });
  DisplayConfiguration d;
  if (!root["name"].is_string())
  {
    c.fail("/name", "must be a string");
  }
  d.Name = root["name"].get<std::string>();
  if (root.contains("description"))
  {
    if (!root["description"].is_string())
    {
      c.fail("/description", "must be a string");
    }
    d.Description = root["description"].get<std::string>();
  }
  if (root.contains("ipd"))
  {
    d.Ipd = c.number(root["ipd"], "/ipd");
    if (d.Ipd < 0.0 || d.Ipd > 0.2)
    {
      c.fail("/ipd", "must be between 0 and 0.2 m");
    }
  }
  if (root.contains("near"))
  {
    d.Near = c.number(root["near"], "/near");
  }
  if (root.contains("far"))
  {
    d.Far = c.number(root["far"], "/far");
  }
  if (!(d.Near > 0.0))
  {
    c.fail("/near", "must be greater than 0");
  }
  if (!(d.Far > d.Near))
  {
    c.fail("/far", "must be greater than near");
  }
  if (root.contains("stereo"))
  {
    if (!root["stereo"].is_string())
    {
      c.fail("/stereo", "must be a string");
    }
    d.Stereo = root["stereo"].get<std::string>();
  }
  const json& screens = root["screens"];
  if (!screens.is_array() || screens.empty())
  {
    c.fail("/screens", "must be a non-empty array of screens");
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < screens.size(); ++i)
  {
    const std::string p = "/screens/" + std::to_string(i);
    const json& s = screens[i];
    c.keys(s,
      p,
      { "name", "lower_left", "lower_right", "upper_left", "pixels" },
      { "name", "lower_left", "lower_right", "upper_left" });
    Screen screen;
    if (!s["name"].is_string() || s["name"].get<std::string>().empty())
    {
      c.fail(p + "/name", "must be a non-empty string");
    }
    screen.Name = s["name"].get<std::string>();
    if (!names.insert(screen.Name).second)
    {
      c.fail(p + "/name", "screen name '" + screen.Name + "' is used twice");
    }
    screen.LowerLeft = c.vec3(s["lower_left"], p + "/lower_left");
    screen.LowerRight = c.vec3(s["lower_right"], p + "/lower_right");
    screen.UpperLeft = c.vec3(s["upper_left"], p + "/upper_left");
    const Vec3 across = { screen.LowerRight[0] - screen.LowerLeft[0],
      screen.LowerRight[1] - screen.LowerLeft[1],
      screen.LowerRight[2] - screen.LowerLeft[2] };
    const Vec3 upward = { screen.UpperLeft[0] - screen.LowerLeft[0],
      screen.UpperLeft[1] - screen.LowerLeft[1],
      screen.UpperLeft[2] - screen.LowerLeft[2] };
    const double w = length(across), h = length(upward);
    if (w < 1e-6 || h < 1e-6)
    {
      c.fail(p, "the screen has zero area (corners coincide)");
    }
    const double cosine =
      (across[0] * upward[0] + across[1] * upward[1] + across[2] * upward[2]) / (w * h);
    if (std::abs(cosine) > 1e-6)
    {
      std::ostringstream msg;
      msg << "the corners are not rectangular: lower_left->lower_right and "
             "lower_left->upper_left meet at "
          << std::acos(std::max(-1.0, std::min(1.0, cosine))) * 180.0 / M_PI << " degrees, not 90";
      c.fail(p, msg.str());
    }
    if (s.contains("pixels"))
    {
      const json& px = s["pixels"];
      if (!px.is_array() || px.size() != 2 || !px[0].is_number_integer() ||
          !px[1].is_number_integer() || px[0].get<int>() < 1 || px[1].get<int>() < 1)
      {
        c.fail(p + "/pixels", "must be [width, height] in whole pixels >= 1");
      }
      screen.PixelsX = px[0].get<int>();
      screen.PixelsY = px[1].get<int>();
    }
    else
    {
      // Square pixels at 1000 per metre is a reasonable preview when none are given.
      screen.PixelsX = std::max(1, static_cast<int>(std::lround(w * 1000)));
      screen.PixelsY = std::max(1, static_cast<int>(std::lround(h * 1000)));
    }
    d.Screens.push_back(screen);
  }
  return d;
}

DisplayConfiguration DisplayConfiguration::load(const std::string& path)
{
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
  {
    throw Error(path, "no such display configuration file");
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), path);
}

DisplayConfiguration DisplayConfiguration::find(const std::string& nameOrPath)
{
  std::error_code ec;
  if (std::filesystem::exists(nameOrPath, ec) || nameOrPath.find('/') != std::string::npos ||
      nameOrPath.find(".json") != std::string::npos)
  {
    return load(nameOrPath);
  }
  try
  {
    return load(findDataFile("displays/" + nameOrPath + ".json"));
  }
  catch (const Error&)
  {
    throw Error(nameOrPath,
      "no such display configuration (bundled: monitor, workbench, cave4, cave5; or give a "
      "path to a .json file)");
  }
}
} // namespace parallax

namespace parallax
{
Transform DisplayConfiguration::fitToDisplay(const double bounds[6]) const
{
  if (!(bounds[0] <= bounds[1]) || this->Screens.empty())
  {
    return Transform();
  }
  Vec3 centre{ 0, 0, 0 };
  double side = 1e300;
  for (const Screen& s : this->Screens)
  {
    const Vec3 c = s.centre();
    for (int k = 0; k < 3; ++k)
    {
      centre[k] += c[k] / static_cast<double>(this->Screens.size());
    }
    side = std::min(side, std::min(s.width(), s.height()));
  }
  const double dx = bounds[1] - bounds[0], dy = bounds[3] - bounds[2], dz = bounds[5] - bounds[4];
  const double radius = 0.5 * std::sqrt(dx * dx + dy * dy + dz * dz);
  const double scale = radius > 0 ? 0.4 * side / radius : 1.0;
  const Vec3 mid{
    (bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2, (bounds[4] + bounds[5]) / 2
  };
  return Transform::translation(centre) * Transform::scale({ scale, scale, scale }) *
         Transform::translation({ -mid[0], -mid[1], -mid[2] });
}
} // namespace parallax
