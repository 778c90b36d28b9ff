// SPDX-License-Identifier: GPL-3.0-or-later
// Plugins on the command line: loading them at start-up and `parallax plugins`.
#include "pxCliPlugins.h"

#include "pxCliCommand.h"
#include "pxFilterRegistry.h"
#include "pxPluginManager.h"
#include "pxReaderRegistry.h"
#include "pxReporter.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <ostream>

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
    { "status", pluginStateName(r.Status) },
    { "error", r.Error },
    { "readers", r.Readers },
    { "filters", r.Filters },
    { "panels", r.Panels } };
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
      for (const auto& [label, names] :
        { std::pair{ "readers", &r.Readers }, { "filters", &r.Filters }, { "panels", &r.Panels } })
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

const bool registered = registerCliCommand([] { return std::make_unique<PluginsCommand>(); });
} // namespace
} // namespace parallax
