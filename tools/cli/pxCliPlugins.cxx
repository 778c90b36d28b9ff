// SPDX-License-Identifier: GPL-3.0-or-later
// Plugins on the command line: loading them at start-up and `parallax plugins`.
#include "pxCliPlugins.h"

#include "pxCliCommand.h"
#include "pxError.h"
#include "pxFilterRegistry.h"
#include "pxPluginManager.h"
#include "pxReaderRegistry.h"
#include "pxRenderPassRegistry.h"
#include "pxReporter.h"
#include "pxTrackerDriverOpenTrack.h"
#include "pxTrackerDriverRegistry.h"
#ifdef PARALLAX_HAVE_ACOUSTICS
#include "pxSoundSourceRegistry.h"
#endif

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <iomanip>
#include <ostream>
#include <sstream>

namespace parallax
{
PluginManager& cliPluginManager()
{
  static PluginManager manager(ReaderRegistry::instance(), FilterRegistry::instance());
  return manager;
}

void loadCliPlugins(const std::vector<std::string>& extraPaths, Reporter& reporter)
{
  PluginManager& manager = cliPluginManager();
  for (const auto& p : extraPaths)
  {
    manager.addSearchPath(p);
  }
  manager.scan();
  manager.loadAll();
  for (const auto& r : manager.plugins())
  {
    if (r.Status == PluginRecord::State::Failed)
    {
      reporter.warning("plugin " + r.Path + ": " + r.Error);
    }
    for (const auto& w : r.Warnings)
    {
      reporter.warning("plugin " + r.Name + ": " + w);
    }
  }
}

namespace
{
nlohmann::json recordJson(const PluginRecord& r)
{
  return { { "name", r.Name },
    { "path", r.Path },
    { "version", r.Version },
    { "description", r.Description },
    { "sdk_version", r.ApiVersion },
    { "api_revision", r.ApiRevision },
    { "status", pluginStateName(r.Status) },
    { "error", r.Error },
    { "readers", r.Readers },
    { "filters", r.Filters },
    { "panels", r.Panels },
    { "render_passes", r.RenderPasses },
    { "tracker_drivers", r.TrackerDrivers },
    { "sound_sources", r.SoundSources },
    { "mime_types", r.MimeTypes },
    { "warnings", r.Warnings } };
}

class PluginsCommand : public CliCommand
{
public:
  CLI::App* setup(CLI::App& app) override
  {
    CLI::App* sub = app.add_subcommand("plugins",
      "List the plugins on the search path (--plugin-path, PARALLAX_PLUGIN_PATH, the installed "
      "folder) with their status");
    sub->add_flag("--json", this->Json, "Print JSON");
    return sub;
  }

  int run(std::ostream& out, std::ostream&, Reporter&) override
  {
    const PluginManager& manager = cliPluginManager();
    if (this->Json)
    {
      nlohmann::json j = { { "search_path", manager.searchPaths() },
        { "plugins", nlohmann::json::array() } };
      for (const auto& r : manager.plugins())
      {
        j["plugins"].push_back(recordJson(r));
      }
      out << j.dump(2) << "\n";
      return 0;
    }
    out << "Search path:\n";
    for (const auto& p : manager.searchPaths())
    {
      out << "  " << p << "\n";
    }
    if (manager.plugins().empty())
    {
      out << "No plugins found.\n";
    }
    for (const auto& r : manager.plugins())
    {
      out << r.Name << " " << r.Version << "  [" << pluginStateName(r.Status) << "]  " << r.Path
          << "\n";
      if (!r.Description.empty())
      {
        out << "  " << r.Description << "\n";
      }
      if (!r.Error.empty())
      {
        out << "  error: " << r.Error << "\n";
      }
      for (const auto& w : r.Warnings)
      {
        out << "  warning: " << w << "\n";
      }
      for (const auto& [label, names] : { std::pair{ "readers", &r.Readers },
             { "filters", &r.Filters },
             { "panels", &r.Panels },
             { "render passes", &r.RenderPasses },
             { "tracker drivers", &r.TrackerDrivers },
             { "sound sources", &r.SoundSources },
             { "MIME types", &r.MimeTypes } })
      {
        if (!names->empty())
        {
          out << "  " << label << ":";
          for (const auto& n : *names)
          {
            out << " " << n;
          }
          out << "\n";
        }
      }
    }
    return 0;
  }

private:
  bool Json = false;
};

/** `parallax passes [--json]`: the render passes of `render --pass` (built-in and plugins'). */
class PassesCommand : public CliCommand
{
public:
  CLI::App* setup(CLI::App& app) override
  {
    CLI::App* sub = app.add_subcommand(
      "passes", "List the render passes for 'render --pass' and View > Render pass");
    sub->add_flag("--json", this->Json, "Print JSON");
    return sub;
  }

  int run(std::ostream& out, std::ostream&, Reporter&) override
  {
    const auto& entries = RenderPassRegistry::instance().entries();
    if (this->Json)
    {
      nlohmann::json j = nlohmann::json::array();
      for (const auto& e : entries)
      {
        j.push_back({ { "name", e.Name },
          { "label", e.Label },
          { "help", e.Help },
          { "provider", e.Provider } });
      }
      out << j.dump(2) << "\n";
      return 0;
    }
    for (const auto& e : entries)
    {
      out << std::left << std::setw(20) << e.Name << " " << e.Label << "  [" << e.Provider
          << "]\n    " << e.Help << "\n";
    }
    return 0;
  }

private:
  bool Json = false;
};

/** `parallax tracker list|echo`: head-tracker drivers. */
class TrackerCommand : public CliCommand
{
public:
  CLI::App* setup(CLI::App& app) override
  {
    CLI::App* sub = app.add_subcommand("tracker", "Head-tracker drivers: list them, print poses");
    sub->require_subcommand(1);
    this->List = sub->add_subcommand("list", "List the tracker drivers (built-in and plugins')");
    this->List->add_flag("--json", this->Json, "Print JSON");
    this->Echo = sub->add_subcommand("echo",
      "Open a tracker (DRIVER:ARGUMENT[?options], e.g. opentrack:4242 or csv:head.csv) and "
      "print its poses");
    this->Echo->add_option("spec", this->Spec, "Tracker spec")->required();
    this->Echo->add_option("-n,--count", this->Count, "Stop after this many poses")
      ->check(CLI::Range(1, 1000000000))
      ->capture_default_str();
    this->Echo
      ->add_option("--timeout", this->Timeout, "Fail when no pose comes for this many seconds")
      ->check(CLI::Range(0.001, 86400.0))
      ->capture_default_str();
    this->Echo->add_flag("--json", this->EchoJson, "One JSON object per pose and line");
    return sub;
  }

  int run(std::ostream& out, std::ostream& err, Reporter&) override
  {
    const TrackerDriverRegistry& registry = TrackerDriverRegistry::instance();
    if (this->List->parsed())
    {
      if (this->Json)
      {
        nlohmann::json j = nlohmann::json::array();
        for (const auto& e : registry.entries())
        {
          j.push_back({ { "name", e.Name },
            { "label", e.Label },
            { "help", e.Help },
            { "provider", e.Provider } });
        }
        out << j.dump(2) << "\n";
        return 0;
      }
      for (const auto& e : registry.entries())
      {
        out << std::left << std::setw(16) << e.Name << " " << e.Label << "  [" << e.Provider
            << "]\n    " << e.Help << "\n";
      }
      return 0;
    }
    std::unique_ptr<TrackerDriver> driver = registry.open(this->Spec);
    if (auto* udp = dynamic_cast<TrackerDriverOpenTrack*>(driver.get()))
    {
      err << "parallax: listening for OpenTrack UDP on port " << udp->port() << "\n";
    }
    else
    {
      err << "parallax: opened " << this->Spec << "\n";
    }
    err.flush();
    std::string lastProblem;
    long long received = 0;
    while (received < this->Count)
    {
      const std::optional<TrackerSample> s = driver->poll(this->Timeout);
      if (driver->problem() != lastProblem)
      {
        lastProblem = driver->problem();
        err << "parallax: warning: tracker '" << this->Spec << "': " << lastProblem << "\n";
      }
      if (!s)
      {
        if (driver->finished())
        {
          break;
        }
        throw Error("tracker '" + this->Spec + "'",
          "no pose within " + formatSeconds(this->Timeout) + " s (" + std::to_string(received) +
            " of " + std::to_string(this->Count) + " received)");
      }
      ++received;
      const HeadPose& p = s->Pose;
      if (this->EchoJson)
      {
        out << nlohmann::json({ { "t", s->Time },
                                { "position", { p.Position[0], p.Position[1], p.Position[2] } },
                                { "yaw", p.Yaw },
                                { "pitch", p.Pitch },
                                { "roll", p.Roll } })
                 .dump()
            << "\n";
      }
      else
      {
        char line[256];
        std::snprintf(line,
          sizeof line,
          "t=%.4f x=%.4f y=%.4f z=%.4f yaw=%.3f pitch=%.3f roll=%.3f",
          s->Time,
          p.Position[0],
          p.Position[1],
          p.Position[2],
          p.Yaw,
          p.Pitch,
          p.Roll);
        out << line << "\n";
      }
      out.flush();
    }
    driver->close();
    return 0;
  }

private:
  static std::string formatSeconds(double s)
  {
    std::ostringstream o;
    o << s;
    return o.str();
  }

  CLI::App* List = nullptr;
  CLI::App* Echo = nullptr;
  bool Json = false;
  bool EchoJson = false;
  std::string Spec;
  long long Count = 10;
  double Timeout = 5.0;
};

#ifdef PARALLAX_HAVE_ACOUSTICS
/** `parallax sound-sources [--json]`: the signal types of a scene's "sounds" sources. */
class SoundSourcesCommand : public CliCommand
{
public:
  CLI::App* setup(CLI::App& app) override
  {
    CLI::App* sub = app.add_subcommand("sound-sources",
      "List the generated sound-source types of scene \"sounds\" (\"signal\": {\"type\": ...})");
    sub->add_flag("--json", this->Json, "Print JSON");
    return sub;
  }

  int run(std::ostream& out, std::ostream&, Reporter&) override
  {
    const auto& entries = SoundSourceRegistry::instance().entries();
    if (this->Json)
    {
      nlohmann::json j = nlohmann::json::array();
      for (const auto& e : entries)
      {
        nlohmann::json params = nlohmann::json::array();
        for (const auto& p : e.Parameters)
        {
          params.push_back({ { "name", p.Name },
            { "default", p.Default },
            { "minimum", p.Minimum },
            { "maximum", p.Maximum },
            { "help", p.Help } });
        }
        j.push_back({ { "name", e.Name },
          { "label", e.Label },
          { "help", e.Help },
          { "provider", e.Provider },
          { "parameters", params } });
      }
      out << j.dump(2) << "\n";
      return 0;
    }
    for (const auto& e : entries)
    {
      out << std::left << std::setw(16) << e.Name << " " << e.Label << "  [" << e.Provider
          << "]\n    " << e.Help << "\n";
      for (const auto& p : e.Parameters)
      {
        out << "    " << p.Name << " = " << p.Default << " in [" << p.Minimum << ", " << p.Maximum
            << "]: " << p.Help << "\n";
      }
    }
    return 0;
  }

private:
  bool Json = false;
};
const bool soundsRegistered =
  registerCliCommand([] { return std::make_unique<SoundSourcesCommand>(); });
#endif

const bool registered = registerCliCommand([] { return std::make_unique<PluginsCommand>(); });
const bool passesRegistered = registerCliCommand([] { return std::make_unique<PassesCommand>(); });
const bool trackerRegistered =
  registerCliCommand([] { return std::make_unique<TrackerCommand>(); });
} // namespace
} // namespace parallax
