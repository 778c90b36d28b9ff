// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxTrackerDriverRegistry_h
#define pxTrackerDriverRegistry_h

#include "ParallaxDisplayModule.h"

#include "pxTrackerDriver.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace parallax
{
/** A tracker driver: its name (the spec's DRIVER), help and factory. */
struct PARALLAXDISPLAY_EXPORT TrackerDriverEntry
{
  std::string Name;
  std::string Label;
  /** What the ARGUMENT and the options mean, and the units. */
  std::string Help;
  std::function<std::unique_ptr<TrackerDriver>()> Create;
  /** "built-in" or the plugin's name. */
  std::string Provider = "built-in";
};

/**
 * The registry of head-tracker drivers behind `parallax tracker`, the Display panel and
 * plugins (PluginRegistrar::addTrackerDriver). Built-ins: csv (a recorded head trajectory,
 * TrackerDriverCsv) and opentrack (OpenTrack's "UDP over network" output,
 * TrackerDriverOpenTrack). A later entry with the same name replaces the earlier one.
 */
class PARALLAXDISPLAY_EXPORT TrackerDriverRegistry
{
public:
  TrackerDriverRegistry() = default;
  static TrackerDriverRegistry& instance();
  static void registerBuiltins(TrackerDriverRegistry& registry);

  void add(TrackerDriverEntry entry);
  const TrackerDriverEntry* find(const std::string& name) const;
  const std::vector<TrackerDriverEntry>& entries() const { return this->Entries; }
  std::string names() const;

  /** Parse spec, create its driver and open it; throws parallax::Error naming the spec. */
  std::unique_ptr<TrackerDriver> open(const std::string& spec) const;

private:
  std::vector<TrackerDriverEntry> Entries;
};
} // namespace parallax

#endif
