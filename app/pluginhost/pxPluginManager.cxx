// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxPluginManager.h"

#include "pxFilterRegistry.h"
#include "pxReaderRegistry.h"
#include "pxRenderPassRegistry.h"
#include "pxTrackerDriverRegistry.h"
#ifdef PARALLAX_HAVE_ACOUSTICS
#include "pxSoundSourceRegistry.h"
#endif

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>
#include <QPluginLoader>

#include <vtkAlgorithm.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

namespace parallax
{
struct PluginManager::Loaders
{
  std::vector<std::unique_ptr<QPluginLoader>> List;
};

namespace
{
std::vector<std::string> strings(const QJsonValue& value)
{
  std::vector<std::string> out;
  for (const QJsonValue& v : value.toArray())
  {
    out.push_back(v.toString().toStdString());
  }
  return out;
}

// ReaderEntry as plugins of earlier API revisions lay it out (frozen: never change these).
// Later revisions only append members, so an older plugin's object is a prefix of today's.
/** Revision 1 (tests/plugins/api_r1/pxReaderRegistry.h). */
struct ReaderEntryRevision1
{
  std::string Name;
  std::vector<std::string> Extensions;
  std::function<vtkSmartPointer<vtkAlgorithm>(const std::string& path)> Create;
  std::function<std::string(const std::string& path)> Check;
};
/** Revision 2: + Folders. */
struct ReaderEntryRevision2 : ReaderEntryRevision1
{
  bool Folders = false;
};

/** Collects a plugin's registrations; nothing reaches the registries unless all is well. */
class StagingRegistrar : public PluginRegistrar
{
public:
  StagingRegistrar(std::vector<std::string> paths, int revision)
    : Paths(std::move(paths))
    , Revision(revision)
  {
  }
  void addReader(ReaderEntry entry) override
  {
    if (this->Revision >= 3)
    {
      this->Readers.push_back(std::move(entry));
      return;
    }
    // The plugin built the object with an older, shorter layout (passed by reference under
    // the Itanium C++ ABI; the plugin destroys it): read only the members that revision had.
    const void* raw = &entry;
    const auto* old = static_cast<const ReaderEntryRevision1*>(raw);
    ReaderEntry e;
    e.Name = old->Name;
    e.Extensions = old->Extensions;
    e.Create = old->Create;
    e.Check = old->Check;
    if (this->Revision == 2)
    {
      e.Folders = static_cast<const ReaderEntryRevision2*>(raw)->Folders;
    }
    this->Readers.push_back(std::move(e));
  }
  void addFilter(FilterEntry entry) override { this->Filters.push_back(std::move(entry)); }
  void addPanel(PanelEntry entry) override { this->Panels.push_back(std::move(entry)); }
  int apiVersion() const override { return PARALLAX_PLUGIN_API_VERSION; }
  void addRenderPass(const RenderPassEntry& entry) override { this->Passes.push_back(entry); }
  void addTrackerDriver(const TrackerDriverEntry& entry) override
  {
    this->Trackers.push_back(entry);
  }
  void addSoundSource(const SoundSourceEntry& entry) override
  {
#ifdef PARALLAX_HAVE_ACOUSTICS
    this->Sounds.push_back(entry);
#else
    (void)entry;
    throw std::runtime_error("this Parallax was built without Parallax::Acoustics; it cannot "
                             "take sound sources");
#endif
  }
  std::vector<std::string> searchPaths() const override { return this->Paths; }
  void reportProblem(const std::string& message) override { this->Problems.push_back(message); }

  std::vector<ReaderEntry> Readers;
  std::vector<FilterEntry> Filters;
  std::vector<PanelEntry> Panels;
  std::vector<RenderPassEntry> Passes;
  std::vector<TrackerDriverEntry> Trackers;
#ifdef PARALLAX_HAVE_ACOUSTICS
  std::vector<SoundSourceEntry> Sounds;
#endif
  std::vector<std::string> Problems;
  std::vector<std::string> Paths;
  int Revision;
};

/**
 * The first problem with named entries of one kind: no name or factory, a name another
 * plugin registered (taken), or a name repeated in this plugin; "" if none.
 */
template<class Entry, class HasFactory>
std::string checkNames(const std::vector<Entry>& entries,
  const std::set<std::string>& taken,
  const char* kind,
  HasFactory hasFactory)
{
  std::set<std::string> seen;
  for (const Entry& e : entries)
  {
    if (e.Name.empty() || !hasFactory(e))
    {
      return std::string("registration rejected: a ") + kind + " without a name or factory";
    }
    if (taken.count(e.Name))
    {
      return std::string("registration rejected: another plugin already registered a ") + kind +
             " named '" + e.Name + "'";
    }
    if (!seen.insert(e.Name).second)
    {
      return std::string("registration rejected: the plugin registers the ") + kind + " '" +
             e.Name + "' twice";
    }
  }
  return "";
}

std::string executableDir()
{
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.parent_path().string();
}
} // namespace

const char* pluginStateName(PluginRecord::State state)
{
  switch (state)
  {
    case PluginRecord::State::Available:
      return "available";
    case PluginRecord::State::Loaded:
      return "loaded";
    case PluginRecord::State::Failed:
      return "failed";
    case PluginRecord::State::Disabled:
      return "disabled";
  }
  return "available";
}

PluginManager::PluginManager(ReaderRegistry& readers, FilterRegistry& filters)
  : Readers(readers)
  , Filters(filters)
  , Libraries(new Loaders)
{
}

// Loaded libraries stay mapped: the registries keep std::functions whose code lives there.
PluginManager::~PluginManager()
{
  for (auto& loader : this->Libraries->List)
  {
    (void)loader.release();
  }
}

std::string PluginManager::installedPluginDir()
{
  const std::string dir = executableDir();
  if (dir.empty())
  {
    return "";
  }
  return (std::filesystem::path(dir) / ".." / PARALLAX_INSTALL_LIBDIR / "parallax" / "plugins")
    .lexically_normal()
    .string();
}

std::vector<std::string> PluginManager::defaultSearchPaths()
{
  std::vector<std::string> paths;
  if (const char* env = std::getenv("PARALLAX_PLUGIN_PATH"))
  {
    std::stringstream in(env);
    std::string item;
    while (std::getline(in, item, ':'))
    {
      if (!item.empty())
      {
        paths.push_back(item);
      }
    }
  }
  const std::string installed = installedPluginDir();
  if (!installed.empty())
  {
    paths.push_back(installed);
  }
  return paths;
}

void PluginManager::addSearchPath(const std::string& folder)
{
  this->ExtraPaths.push_back(folder);
}

std::vector<std::string> PluginManager::searchPaths() const
{
  std::vector<std::string> paths = this->ExtraPaths;
  for (const auto& p : defaultSearchPaths())
  {
    paths.push_back(p);
  }
  return paths;
}

void PluginManager::scan()
{
  std::vector<PluginRecord> found;
  std::set<std::string> seenFiles;
  for (const std::string& folder : this->searchPaths())
  {
    const QDir dir(QString::fromStdString(folder));
    if (!dir.exists())
    {
      continue;
    }
    const QFileInfoList files =
      dir.entryInfoList({ QStringLiteral("*.so") }, QDir::Files | QDir::Readable, QDir::Name);
    for (const QFileInfo& file : files)
    {
      const std::string path = file.canonicalFilePath().toStdString();
      if (!seenFiles.insert(path).second)
      {
        continue;
      }
      PluginRecord r;
      r.Path = path;
      r.Name = file.completeBaseName().toStdString();
      QPluginLoader loader(file.absoluteFilePath());
      const QJsonObject meta = loader.metaData();
      if (meta.isEmpty())
      {
        r.Status = PluginRecord::State::Failed;
        r.Error = "not a Qt plugin (the library has no plugin metadata)";
        found.push_back(std::move(r));
        continue;
      }
      r.Iid = meta.value(QStringLiteral("IID")).toString().toStdString();
      const QJsonObject data = meta.value(QStringLiteral("MetaData")).toObject();
      if (data.contains(QStringLiteral("name")))
      {
        r.Name = data.value(QStringLiteral("name")).toString().toStdString();
      }
      r.Version = data.value(QStringLiteral("version")).toString().toStdString();
      r.Description = data.value(QStringLiteral("description")).toString().toStdString();
      r.ApiVersion = data.value(QStringLiteral("sdk_version")).toInt(0);
      const QJsonObject provides = data.value(QStringLiteral("provides")).toObject();
      r.ApiRevision = data.contains(QStringLiteral("api_revision"))
                        ? data.value(QStringLiteral("api_revision")).toInt(1)
                        : (provides.contains(QStringLiteral("render_passes")) ? 2 : 1);
      r.Readers = strings(provides.value(QStringLiteral("readers")));
      r.Filters = strings(provides.value(QStringLiteral("filters")));
      r.Panels = strings(provides.value(QStringLiteral("panels")));
      r.RenderPasses = strings(provides.value(QStringLiteral("render_passes")));
      r.TrackerDrivers = strings(provides.value(QStringLiteral("tracker_drivers")));
      r.SoundSources = strings(provides.value(QStringLiteral("sound_sources")));
      for (const QJsonValue& mime : provides.value(QStringLiteral("mime_types")).toArray())
      {
        const QJsonObject m = mime.toObject();
        std::string text = m.value(QStringLiteral("type")).toString().toStdString() + ":";
        for (const std::string& pattern : strings(m.value(QStringLiteral("patterns"))))
        {
          text += " " + pattern;
        }
        r.MimeTypes.push_back(text);
      }
      const std::string prefix = "org.parallax.Plugin/";
      if (r.Iid != ParallaxPlugin_iid)
      {
        r.Status = PluginRecord::State::Failed;
        if (r.Iid.rfind(prefix, 0) == 0)
        {
          r.Error = "built for plugin API version " + r.Iid.substr(prefix.size()) +
                    "; this Parallax provides version " +
                    std::to_string(PARALLAX_PLUGIN_API_VERSION) +
                    " (rebuild the plugin against this SDK)";
        }
        else
        {
          r.Error = "not a Parallax plugin (interface '" + r.Iid + "', expected '" +
                    ParallaxPlugin_iid + "')";
        }
      }
      else if (r.Name.empty())
      {
        r.Status = PluginRecord::State::Failed;
        r.Error = "the plugin metadata has no name";
      }
      else if (r.ApiRevision < 1 || r.ApiRevision > PARALLAX_PLUGIN_API_REVISION)
      {
        r.Status = PluginRecord::State::Failed;
        r.Error = "built for plugin API revision " + std::to_string(r.ApiRevision) +
                  " of version " + std::to_string(PARALLAX_PLUGIN_API_VERSION) +
                  "; this Parallax provides revisions 1 to " +
                  std::to_string(PARALLAX_PLUGIN_API_REVISION) + " (update Parallax)";
      }
      else
      {
        auto same = std::find_if(found.begin(),
          found.end(),
          [&](const PluginRecord& o)
          { return o.Name == r.Name && o.Status != PluginRecord::State::Failed; });
        if (same != found.end())
        {
          r.Status = PluginRecord::State::Failed;
          r.Error = "another plugin named '" + r.Name + "' comes first on the search path (" +
                    same->Path + ")";
        }
      }
      found.push_back(std::move(r));
    }
  }
  // Keep the state of plugins loaded before a rescan.
  for (PluginRecord& r : found)
  {
    for (const PluginRecord& old : this->Records)
    {
      if (old.Path == r.Path && old.Status == PluginRecord::State::Loaded)
      {
        r = old;
      }
    }
  }
  this->Records = std::move(found);
}

int PluginManager::loadAll(const std::set<std::string>& disabled)
{
  int loaded = 0;
  for (PluginRecord& r : this->Records)
  {
    if (r.Status != PluginRecord::State::Available && r.Status != PluginRecord::State::Disabled)
    {
      continue;
    }
    if (disabled.count(r.Name))
    {
      r.Status = PluginRecord::State::Disabled;
      continue;
    }
    this->load(r);
    loaded += r.Status == PluginRecord::State::Loaded ? 1 : 0;
  }
  return loaded;
}

void PluginManager::load(PluginRecord& r)
{
  auto loader = std::make_unique<QPluginLoader>(QString::fromStdString(r.Path));
  // Resolve every symbol now: a missing one is an error here, not a crash later.
  loader->setLoadHints(QLibrary::ResolveAllSymbolsHint);
  if (!loader->load())
  {
    r.Status = PluginRecord::State::Failed;
    r.Error = "cannot load: " + loader->errorString().toStdString();
    return;
  }
  QObject* root = loader->instance();
  Plugin* plugin = root ? qobject_cast<Plugin*>(root) : nullptr;
  if (!plugin)
  {
    r.Status = PluginRecord::State::Failed;
    r.Error = "the plugin's root object does not implement parallax::Plugin";
    loader->unload();
    return;
  }
  StagingRegistrar staged(this->searchPaths(), r.ApiRevision);
  try
  {
    plugin->registerComponents(staged);
  }
  catch (const std::exception& e)
  {
    r.Status = PluginRecord::State::Failed;
    r.Error = std::string("registration failed: ") + e.what();
    this->Libraries->List.push_back(std::move(loader)); // its code may still be referenced
    return;
  }
  catch (...)
  {
    r.Status = PluginRecord::State::Failed;
    r.Error = "registration failed with an unknown exception";
    this->Libraries->List.push_back(std::move(loader));
    return;
  }
  // Duplicates: names another plugin registered, or repeated within this plugin.
  std::set<std::string> readers, filters;
  for (const auto& e : staged.Readers)
  {
    if (e.Name.empty() || !e.Create || this->ReaderNames.count(e.Name) ||
        !readers.insert(e.Name).second)
    {
      r.Status = PluginRecord::State::Failed;
      r.Error = e.Name.empty() || !e.Create
                  ? "registration rejected: a reader without a name or factory"
                  : "registration rejected: another plugin already registered a reader named '" +
                      e.Name + "'";
      this->Libraries->List.push_back(std::move(loader));
      return;
    }
  }
  for (const auto& e : staged.Filters)
  {
    if (e.Name.empty() || !e.Create || this->FilterNames.count(e.Name) ||
        !filters.insert(e.Name).second)
    {
      r.Status = PluginRecord::State::Failed;
      r.Error = e.Name.empty() || !e.Create
                  ? "registration rejected: a filter without a name or factory"
                  : "registration rejected: another plugin already registered a filter named '" +
                      e.Name + "'";
      this->Libraries->List.push_back(std::move(loader));
      return;
    }
  }
  for (const auto& p : staged.Panels)
  {
    for (const auto& existing : this->Panels)
    {
      if (existing.Name == p.Name)
      {
        r.Status = PluginRecord::State::Failed;
        r.Error =
          "registration rejected: another plugin already registered a panel named '" + p.Name + "'";
        this->Libraries->List.push_back(std::move(loader));
        return;
      }
    }
  }
  std::string rejected = checkNames(
    staged.Passes, this->PassNames, "render pass", [](const auto& e) { return bool(e.Create); });
  if (rejected.empty())
  {
    rejected = checkNames(staged.Trackers,
      this->TrackerNames,
      "tracker driver",
      [](const auto& e) { return bool(e.Create); });
  }
#ifdef PARALLAX_HAVE_ACOUSTICS
  if (rejected.empty())
  {
    rejected = checkNames(staged.Sounds,
      this->SoundNames,
      "sound source",
      [](const auto& e) { return bool(e.Generate); });
  }
#endif
  if (!rejected.empty())
  {
    r.Status = PluginRecord::State::Failed;
    r.Error = rejected;
    this->Libraries->List.push_back(std::move(loader));
    return;
  }
  r.Readers.clear();
  r.Filters.clear();
  r.Panels.clear();
  for (auto& e : staged.Readers)
  {
    r.Readers.push_back(e.Name);
    this->ReaderNames.insert(e.Name);
    this->Readers.add(std::move(e));
  }
  for (auto& e : staged.Filters)
  {
    r.Filters.push_back(e.Name);
    this->FilterNames.insert(e.Name);
    e.Provider = r.Name;
    this->Filters.add(std::move(e));
  }
  for (auto& p : staged.Panels)
  {
    r.Panels.push_back(p.Name);
    this->Panels.push_back(std::move(p));
  }
  r.RenderPasses.clear();
  for (auto& e : staged.Passes)
  {
    r.RenderPasses.push_back(e.Name);
    this->PassNames.insert(e.Name);
    e.Provider = r.Name;
    RenderPassRegistry::instance().add(std::move(e));
  }
  r.TrackerDrivers.clear();
  for (auto& e : staged.Trackers)
  {
    r.TrackerDrivers.push_back(e.Name);
    this->TrackerNames.insert(e.Name);
    e.Provider = r.Name;
    TrackerDriverRegistry::instance().add(std::move(e));
  }
  r.SoundSources.clear();
#ifdef PARALLAX_HAVE_ACOUSTICS
  for (auto& e : staged.Sounds)
  {
    r.SoundSources.push_back(e.Name);
    this->SoundNames.insert(e.Name);
    e.Provider = r.Name;
    SoundSourceRegistry::instance().add(std::move(e));
  }
#endif
  r.Warnings = std::move(staged.Problems);
  r.Status = PluginRecord::State::Loaded;
  r.Error.clear();
  this->Libraries->List.push_back(std::move(loader));
}
} // namespace parallax
