// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxCliPlugins_h
#define pxCliPlugins_h

#include <string>
#include <vector>

namespace parallax
{
class PluginManager;
class Reporter;

/** The command line's plugin manager (registers into the process-wide registries). */
PluginManager& cliPluginManager();
/**
 * Scan the search path (extraPaths first, from --plugin-path) and load every plugin; failures
 * are kept in the records (shown by `parallax plugins`) and reported as warnings.
 */
void loadCliPlugins(const std::vector<std::string>& extraPaths, Reporter& reporter);
} // namespace parallax

#endif
