// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxViewerSetup.h"

#include "pxError.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iterator>

namespace parallax
{
ViewerSetup ViewerSetup::fromSceneSections(const std::string& displayJson,
  const std::string& headJson,
  const std::string& source,
  const std::string& baseDir)
{
  using json = nlohmann::json;
  auto fail = [&](const std::string& pointer, const std::string& what)
  { throw Error(source, "at " + pointer + ": " + what); };
  ViewerSetup setup;
  if (displayJson.empty())
  {
    fail("/display", "missing: the scene has no display section");
  }
  const json d = json::parse(displayJson);
  if (!d.is_object() || !d.contains("configuration"))
  {
    fail("/display", "must be an object with a \"configuration\"");
  }
  for (auto it = d.begin(); it != d.end(); ++it)
  {
    static const char* known[] = { "configuration", "stereo", "screen", "ipd", "near", "far" };
    if (std::find(std::begin(known), std::end(known), it.key()) == std::end(known))
    {
      fail("/display/" + it.key(),
        "unknown key (expected configuration, stereo, screen, ipd, near, far)");
    }
  }
  const json& c = d["configuration"];
  if (c.is_string())
  {
    std::string name = c.get<std::string>();
    const std::filesystem::path p(name);
    if (p.is_relative() && (name.find('/') != std::string::npos || p.extension() == ".json"))
    {
      name = (std::filesystem::path(baseDir) / p).string();
    }
    setup.Display = DisplayConfiguration::find(name);
  }
  else if (c.is_object())
  {
    setup.Display = DisplayConfiguration::parse(c.dump(), source + " (display/configuration)");
  }
  else
  {
    fail("/display/configuration", "must be a bundled name, a path or a configuration object");
  }
  auto number = [&](const char* key, double lo, double hi, double& target)
  {
    if (!d.contains(key))
    {
      return;
    }
    if (!d[key].is_number() || !std::isfinite(d[key].get<double>()) || d[key].get<double>() < lo ||
        d[key].get<double>() > hi)
    {
      fail(std::string("/display/") + key,
        "must be a number between " + std::to_string(lo) + " and " + std::to_string(hi));
    }
    target = d[key].get<double>();
  };
  number("ipd", 0.0, 0.2, setup.Display.Ipd);
  number("near", 1e-6, 1e6, setup.Display.Near);
  number("far", 1e-6, 1e9, setup.Display.Far);
  if (!(setup.Display.Far > setup.Display.Near))
  {
    fail("/display/far", "must be greater than near");
  }
  if (d.contains("screen"))
  {
    if (!d["screen"].is_string())
    {
      fail("/display/screen", "must be a screen name");
    }
    setup.ScreenName = d["screen"].get<std::string>();
    bool found = false;
    for (const Screen& s : setup.Display.Screens)
    {
      found = found || s.Name == setup.ScreenName;
    }
    if (!found)
    {
      fail("/display/screen", "no screen '" + setup.ScreenName + "' in " + setup.Display.Name);
    }
  }
  if (d.contains("stereo"))
  {
    if (!d["stereo"].is_string())
    {
      fail("/display/stereo", "must be a string");
    }
    setup.Stereo = d["stereo"].get<std::string>();
  }
  if (!headJson.empty())
  {
    const json h = json::parse(headJson);
    if (!h.is_object() || !h.contains("position") || !h["position"].is_array() ||
        h["position"].size() != 3)
    {
      fail("/head_pose/position", "must be [x, y, z] in metres");
    }
    for (int k = 0; k < 3; ++k)
    {
      if (!h["position"][k].is_number() || !std::isfinite(h["position"][k].get<double>()))
      {
        fail("/head_pose/position/" + std::to_string(k), "must be a finite number");
      }
      setup.Head.Position[k] = h["position"][k].get<double>();
    }
    for (auto it = h.begin(); it != h.end(); ++it)
    {
      const std::string& key = it.key();
      if (key == "position")
      {
        continue;
      }
      if (key != "yaw" && key != "pitch" && key != "roll")
      {
        fail("/head_pose/" + key, "unknown key (expected position, yaw, pitch, roll)");
      }
      if (!it->is_number())
      {
        fail("/head_pose/" + key, "must be a number of degrees");
      }
      (key == "yaw"      ? setup.Head.Yaw
        : key == "pitch" ? setup.Head.Pitch
                         : setup.Head.Roll) = it->get<double>();
    }
    setup.HasHead = true;
  }
  return setup;
}
} // namespace parallax
