// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxCliCommand_h
#define pxCliCommand_h

#include <nlohmann/json.hpp>

#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace CLI
{
class App;
}

namespace parallax
{
class Reporter;

/**
 * One subcommand of `parallax`, contributed by a feature area. Each area keeps its
 * subcommands in the folder tools/cli/commands/<Module>/ (compiled only when the module
 * Parallax::<Module> is part of the build) and registers them at start-up:
 *
 *   namespace { const bool registered = parallax::registerCliCommand(
 *     [] { return std::make_unique<MyCommand>(); }); }
 *
 * Conventions (the same as the built-in commands): a parallax::Error thrown from run() becomes
 * "parallax: error: <what>" on stderr and exit status 2 (bad usage or unreadable input); any
 * other exception exit status 1. Results go to out, diagnostics to the reporter / err.
 */
class CliCommand
{
public:
  virtual ~CliCommand() = default;
  /** Add the subcommand with its options to app and return it. */
  virtual CLI::App* setup(CLI::App& app) = 0;
  /** Run the parsed subcommand; returns the exit status. */
  virtual int run(std::ostream& out, std::ostream& err, Reporter& reporter) = 0;
};

using CliCommandFactory = std::function<std::unique_ptr<CliCommand>()>;

/** Register a subcommand; returns true so it can initialise a namespace-scope constant. */
bool registerCliCommand(CliCommandFactory factory);
const std::vector<CliCommandFactory>& cliCommandFactories();

/**
 * `parallax info` for formats that are not plain datasets (motion capture, HRTFs, ...):
 * files whose lower-case extension (with the dot) is listed go to Describe instead of the
 * reader registry. Describe returns the JSON object that `info --json` prints; Text, when set,
 * formats the plain-text form (default: the JSON, indented). Throw parallax::Error for files
 * that cannot be read.
 */
struct CliInfoProvider
{
  std::vector<std::string> Extensions;
  std::function<nlohmann::json(const std::string& path, Reporter& reporter)> Describe;
  std::function<std::string(const nlohmann::json& facts)> Text;
  /**
   * Optional content test for shared extensions (".csv"): when set, the provider describes
   * only files it accepts; others go to the next provider or to the generic dataset facts.
   */
  std::function<bool(const std::string& path)> Sniff = nullptr;
};

bool registerCliInfoProvider(CliInfoProvider provider);
/**
 * The provider for path's extension whose Sniff (if any) accepts the file; providers with a
 * Sniff are asked first. nullptr when none takes it.
 */
const CliInfoProvider* findCliInfoProvider(const std::string& path);

/**
 * Work to do once before any command runs, such as adding a module's readers to
 * ReaderRegistry::instance() so `info`, `render` and scene files can open its formats.
 */
bool registerCliStartup(std::function<void()> action);
void runCliStartup();
} // namespace parallax

#endif
