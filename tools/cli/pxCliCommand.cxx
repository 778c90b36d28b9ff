// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxCliCommand.h"

#include "pxReaderRegistry.h"

#include <utility>

namespace parallax
{
namespace
{
// Function-local statics: registration runs during static initialisation of other files.
std::vector<CliCommandFactory>& commands()
{
  static std::vector<CliCommandFactory> list;
  return list;
}

std::vector<CliInfoProvider>& infoProviders()
{
  static std::vector<CliInfoProvider> list;
  return list;
}

std::vector<std::function<void()>>& startupActions()
{
  static std::vector<std::function<void()>> list;
  return list;
}
} // namespace

bool registerCliCommand(CliCommandFactory factory)
{
  commands().push_back(std::move(factory));
  return true;
}

const std::vector<CliCommandFactory>& cliCommandFactories()
{
  return commands();
}

bool registerCliInfoProvider(CliInfoProvider provider)
{
  infoProviders().push_back(std::move(provider));
  return true;
}

const CliInfoProvider* findCliInfoProvider(const std::string& path)
{
  const std::string ext = ReaderRegistry::extensionOf(path);
  for (const auto& p : infoProviders())
  {
    for (const auto& e : p.Extensions)
    {
      if (e == ext)
      {
        return &p;
      }
    }
  }
  return nullptr;
}

bool registerCliStartup(std::function<void()> action)
{
  startupActions().push_back(std::move(action));
  return true;
}

void runCliStartup()
{
  static bool done = false;
  if (done)
  {
    return;
  }
  done = true;
  for (const auto& a : startupActions())
  {
    a();
  }
}
} // namespace parallax
