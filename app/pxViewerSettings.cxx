// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxViewerSettings.h"

#include "pxError.h"
#include "pxScene.h"
#include "pxViewerSetup.h"

#include <nlohmann/json.hpp>

#include <filesystem>

namespace parallax
{
namespace gui
{
namespace
{
using json = nlohmann::json;

/** The rule of ViewerSetup::fromSceneSections: such a string is a path, not a bundled name. */
bool looksLikePath(const std::string& text)
{
  return text.find('/') != std::string::npos || std::filesystem::path(text).extension() == ".json";
}

std::string absolutePath(const std::string& path, const std::string& baseDir)
{
  namespace fs = std::filesystem;
  fs::path p(path);
  if (p.is_relative())
  {
    p = fs::path(baseDir.empty() ? std::string(".") : baseDir) / p;
  }
  std::error_code ec;
  const fs::path abs = fs::absolute(p, ec);
  return (ec ? p : abs).lexically_normal().string();
}

std::string modeList()
{
  std::string out;
  for (StereoMode m : allStereoModes())
  {
    out += (out.empty() ? "" : ", ") + std::string(stereoModeName(m));
  }
  return out;
}
} // namespace

ViewerSettings ViewerSettings::defaults()
{
  ViewerSettings s;
  try
  {
    s.loadConfiguration(Source::Bundled, "monitor");
  }
  catch (const std::exception&)
  {
    // No bundled data (a broken install): a monitor of its own, so the app still starts;
    // choosing a bundled configuration then says what is missing.
    s.Display = DisplayConfiguration();
    s.Display.Name = "Desktop monitor (built in)";
    s.Display.Stereo = "anaglyph";
    Screen monitor;
    monitor.Name = "monitor";
    s.Display.Screens.push_back(monitor);
  }
  if (!parseStereoMode(s.Display.Stereo, s.Mode))
  {
    s.Mode = StereoMode::Mono;
  }
  return s;
}

void ViewerSettings::loadConfiguration(Source from, const std::string& reference)
{
  DisplayConfiguration display;
  std::string ref = reference;
  switch (from)
  {
    case Source::Bundled:
      display = DisplayConfiguration::find(reference);
      break;
    case Source::File:
      ref = absolutePath(reference, std::string());
      display = DisplayConfiguration::load(ref);
      break;
    case Source::Inline:
      display = DisplayConfiguration::parse(this->InlineJson, reference);
      break;
  }
  this->From = from;
  this->Reference = ref;
  this->Display = std::move(display);
  this->ScreenIndex = 0;
  this->Ipd = this->Display.Ipd;
  this->Near = this->Display.Near;
  this->Far = this->Display.Far;
}

HeadPose ViewerSettings::defaultHead(const DisplayConfiguration& display)
{
  HeadPose head;
  if (!display.Screens.empty())
  {
    const Screen& first = display.Screens.front();
    const Vec3 c = first.centre(), n = first.normal();
    head.Position = { c[0] + 0.6 * n[0], c[1] + 0.6 * n[1], c[2] + 0.6 * n[2] };
  }
  return head;
}

const Screen& ViewerSettings::screen() const
{
  const int n = static_cast<int>(this->Display.Screens.size());
  if (n == 0)
  {
    throw Error(this->Display.Name, "the display configuration has no screens");
  }
  return this->Display.Screens[static_cast<std::size_t>(
    this->ScreenIndex >= 0 && this->ScreenIndex < n ? this->ScreenIndex : 0)];
}

bool ViewerSettings::sceneHasDisplay(const Scene& scene)
{
  return scene.Extensions.count("display") > 0;
}

ViewerSettings ViewerSettings::fromScene(const Scene& scene, const std::string& sourceName)
{
  const auto display = scene.Extensions.find("display");
  const auto head = scene.Extensions.find("head_pose");
  const std::string displayText = display == scene.Extensions.end() ? "" : display->second;
  const std::string headText = head == scene.Extensions.end() ? "" : head->second;
  ViewerSetup setup;
  try
  {
    setup = ViewerSetup::fromSceneSections(displayText, headText, sourceName, scene.BaseDir);
  }
  catch (const Error& e)
  {
    if (e.subject() == sourceName)
    {
      throw;
    }
    // A configuration the scene names could not be loaded: say which scene named it.
    throw Error(sourceName, "at /display/configuration: " + std::string(e.what()));
  }

  ViewerSettings s;
  const json d = json::parse(displayText);
  const json& c = d.at("configuration");
  if (c.is_string())
  {
    const std::string name = c.get<std::string>();
    if (looksLikePath(name))
    {
      s.From = Source::File;
      s.Reference = absolutePath(name, scene.BaseDir);
    }
    else
    {
      s.From = Source::Bundled;
      s.Reference = name;
    }
  }
  else
  {
    s.From = Source::Inline;
    s.Reference = setup.Display.Name;
    s.InlineJson = c.dump();
  }
  s.Display = setup.Display;
  s.Ipd = s.Display.Ipd;
  s.Near = s.Display.Near;
  s.Far = s.Display.Far;
  const std::string stereo = setup.Stereo.empty() ? s.Display.Stereo : setup.Stereo;
  if (!parseStereoMode(stereo, s.Mode))
  {
    throw Error(sourceName,
      std::string(
        setup.Stereo.empty() ? "at /display/configuration/stereo" : "at /display/stereo") +
        ": unknown stereo mode '" + stereo + "' (expected one of: " + modeList() + ")");
  }
  s.Head = setup.HasHead ? setup.Head : defaultHead(s.Display);
  return s;
}

std::string ViewerSettings::displaySection() const
{
  json d;
  if (this->From == Source::Inline)
  {
    d["configuration"] = json::parse(this->InlineJson);
  }
  else
  {
    d["configuration"] = this->Reference;
  }
  d["stereo"] = stereoModeName(this->Mode);
  return d.dump();
}

std::string ViewerSettings::headSection() const
{
  json h;
  h["position"] = { this->Head.Position[0], this->Head.Position[1], this->Head.Position[2] };
  h["yaw"] = this->Head.Yaw;
  h["pitch"] = this->Head.Pitch;
  h["roll"] = this->Head.Roll;
  return h.dump();
}

std::string ViewerSettings::relocateDisplaySection(const std::string& displayJson,
  const std::string& baseDir,
  const std::string& targetDir)
{
  namespace fs = std::filesystem;
  json d = json::parse(displayJson, nullptr, false);
  if (d.is_discarded() || !d.is_object() || !d.contains("configuration") ||
      !d["configuration"].is_string())
  {
    return displayJson;
  }
  const std::string name = d["configuration"].get<std::string>();
  if (!looksLikePath(name))
  {
    return displayJson;
  }
  const fs::path abs(absolutePath(name, baseDir));
  std::error_code ec;
  fs::path rel = fs::relative(abs, fs::path(absolutePath(targetDir, std::string())), ec);
  std::string out = (ec || rel.empty()) ? abs.string() : rel.string();
  if (!looksLikePath(out))
  {
    out = "./" + out; // still a path when read back, not a bundled name
  }
  d["configuration"] = out;
  return d.dump();
}

bool ViewerSettings::sameConfiguration(const ViewerSettings& other) const
{
  return this->From == other.From && this->Reference == other.Reference &&
         (this->From != Source::Inline || this->InlineJson == other.InlineJson);
}
} // namespace gui
} // namespace parallax
