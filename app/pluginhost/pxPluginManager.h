// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxPluginManager_h
#define pxPluginManager_h

#include "pxPluginApi.h"

#include <memory>
#include <set>
#include <string>
#include <vector>

namespace parallax
{
class FilterRegistry;
class ReaderRegistry;

/** One plugin library found on the search path, with its metadata and status. */
struct PluginRecord
{
  enum class State
  {
    Available, // found, metadata read, not loaded
    Loaded,    // loaded and registered
    Failed,    // bad metadata, load error, or rejected during registration (see Error)
    Disabled   // found, not loaded because the user switched it off
  };
  std::string Path;
  std::string Name;
  std::string Version;
  std::string Description;
  std::string Iid;
  int ApiVersion = 0;
  /**
   * PARALLAX_PLUGIN_API_REVISION the plugin was built with (metadata "api_revision"; without
   * it 2 when "provides" lists render_passes, else 1). Its entries are read in that layout.
   */
  int ApiRevision = 1;
  /** What the metadata says the plugin provides (listed without loading it). */
  std::vector<std::string> Readers;
  std::vector<std::string> Filters;
  std::vector<std::string> Panels;
  std::vector<std::string> RenderPasses;
  std::vector<std::string> TrackerDrivers;
  std::vector<std::string> SoundSources;
  /** The readers' MIME types with their globs ("text/x-points: *.pts *.xyz"), from the metadata. */
  std::vector<std::string> MimeTypes;
  State Status = State::Available;
  std::string Error;
  /** Problems that did not reject the plugin (PluginRegistrar::reportProblem). */
  std::vector<std::string> Warnings;
};

const char* pluginStateName(PluginRecord::State state);

/**
 * Finds, describes and loads plugins for the CLI and the desktop app.
 *
 * Search paths, in order: folders added with addSearchPath() (--plugin-path, the GUI's plugin
 * manager), then PARALLAX_PLUGIN_PATH (colon-separated), then the installed plugin folder
 * (<executable>/../<libdir>/parallax/plugins, the same in the build tree). scan() reads the JSON
 * metadata of every *.so without loading it; loadAll() loads them. A bad plugin (not a Parallax
 * plugin, another API version, a missing library or symbol, an exception or a duplicate name
 * during registration) is marked Failed with the reason and never stops the others.
 * Readers and filters go to the registries given to the constructor; render passes, tracker
 * drivers and sound sources to RenderPassRegistry, TrackerDriverRegistry and
 * SoundSourceRegistry::instance(). Loaded
 * plugins stay loaded for the life of the process (registries hold their factories).
 */
class PluginManager
{
public:
  PluginManager(ReaderRegistry& readers, FilterRegistry& filters);
  ~PluginManager();
  PluginManager(const PluginManager&) = delete;
  PluginManager& operator=(const PluginManager&) = delete;

  static std::string installedPluginDir();
  /** Folders from PARALLAX_PLUGIN_PATH and the installed folder. */
  static std::vector<std::string> defaultSearchPaths();
  /** Put a folder before the default ones (later calls come after earlier ones). */
  void addSearchPath(const std::string& folder);
  std::vector<std::string> searchPaths() const;

  /** Find plugin libraries and read their metadata (no loading); replaces the list. */
  void scan();
  /** Load every Available plugin whose name is not in disabled; returns how many loaded. */
  int loadAll(const std::set<std::string>& disabled = {});

  const std::vector<PluginRecord>& plugins() const { return this->Records; }
  /** Panels of the loaded plugins, in load order. */
  const std::vector<PanelEntry>& panels() const { return this->Panels; }

private:
  void load(PluginRecord& record);

  ReaderRegistry& Readers;
  FilterRegistry& Filters;
  std::vector<std::string> ExtraPaths;
  std::vector<PluginRecord> Records;
  std::vector<PanelEntry> Panels;
  std::set<std::string> ReaderNames; // registered by plugins so far
  std::set<std::string> FilterNames;
  std::set<std::string> PassNames;
  std::set<std::string> TrackerNames;
  std::set<std::string> SoundNames;
  struct Loaders;
  std::unique_ptr<Loaders> Libraries;
};
} // namespace parallax

#endif
