// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxTrackerDriverRegistry.h"

#include "pxError.h"
#include "pxTrackerDriverCsv.h"
#include "pxTrackerDriverOpenTrack.h"

#include <algorithm>

namespace parallax
{
TrackerDriverRegistry& TrackerDriverRegistry::instance()
{
  static TrackerDriverRegistry registry = []
  {
    TrackerDriverRegistry r;
    registerBuiltins(r);
    return r;
  }();
  return registry;
}

void TrackerDriverRegistry::registerBuiltins(TrackerDriverRegistry& r)
{
  r.add({ "csv",
    "Head trajectory (CSV playback)",
    "csv:FILE[?mode=realtime|samples&loop=1]: a recorded trajectory, a header line and "
    "t,x,y,z[,yaw,pitch,roll] per line (seconds, metres, degrees, t increasing). realtime "
    "(default) gives the interpolated pose at the time since open(); samples gives each "
    "recorded sample once, in order",
    [] { return std::unique_ptr<TrackerDriver>(new TrackerDriverCsv); } });
  r.add({ "opentrack",
    "OpenTrack (UDP over network)",
    "opentrack:[HOST:]PORT[?origin=x,y,z&invert=x,y,z,yaw,pitch,roll]: listens for "
    "OpenTrack's 'UDP over network' output, 48-byte datagrams of six little-endian doubles "
    "x, y, z (centimetres), yaw, pitch, roll (degrees). Position = origin (metres, default "
    "0,0,0.6) + (x, y, z) / 100; angles are taken as Parallax's yaw, pitch, roll; invert "
    "flips the sign of the named axes. HOST defaults to 0.0.0.0, PORT to 4242",
    [] { return std::unique_ptr<TrackerDriver>(new TrackerDriverOpenTrack); } });
}

void TrackerDriverRegistry::add(TrackerDriverEntry entry)
{
  auto same = std::find_if(this->Entries.begin(),
    this->Entries.end(),
    [&](const TrackerDriverEntry& e) { return e.Name == entry.Name; });
  if (same != this->Entries.end())
  {
    *same = std::move(entry);
  }
  else
  {
    this->Entries.push_back(std::move(entry));
  }
}

const TrackerDriverEntry* TrackerDriverRegistry::find(const std::string& name) const
{
  for (const auto& e : this->Entries)
  {
    if (e.Name == name)
    {
      return &e;
    }
  }
  return nullptr;
}

std::string TrackerDriverRegistry::names() const
{
  std::string out;
  for (const auto& e : this->Entries)
  {
    out += (out.empty() ? "" : ", ") + e.Name;
  }
  return out;
}

std::unique_ptr<TrackerDriver> TrackerDriverRegistry::open(const std::string& text) const
{
  const TrackerSpec spec = TrackerSpec::parse(text);
  const TrackerDriverEntry* entry = this->find(spec.Driver);
  if (!entry || !entry->Create)
  {
    throw Error("tracker '" + text + "'",
      "unknown driver '" + spec.Driver + "' (known: " + this->names() + ")");
  }
  std::unique_ptr<TrackerDriver> driver = entry->Create();
  if (!driver)
  {
    throw Error("tracker '" + text + "'", "the driver '" + spec.Driver + "' made no driver");
  }
  try
  {
    driver->open(spec);
  }
  catch (const Error&)
  {
    throw;
  }
  catch (const std::exception& e)
  {
    throw Error("tracker '" + text + "'", e.what());
  }
  return driver;
}
} // namespace parallax
