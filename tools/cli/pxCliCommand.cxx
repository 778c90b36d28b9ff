// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxCliCommand.h"

#include "pxReaderRegistry.h"

#include <algorithm>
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
  const CliInfoProvider* plain = nullptr;
  for (const auto& p : infoProviders())
  {
    if (std::find(p.Extensions.begin(), p.Extensions.end(), ext) == p.Extensions.end())
    {
      continue;
    }
    if (!p.Sniff)
    {
      plain = plain ? plain : &p;
      continue;
    }
    bool accepted = false;
    try
    {
      accepted = p.Sniff(path);
    }
    catch (...)
    {
      accepted = false; // the generic path reports why the file cannot be read
    }
    if (accepted)
    {
      return &p;
    }
  }
  return plain;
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
