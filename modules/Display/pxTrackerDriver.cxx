// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxTrackerDriver.h"

#include "pxError.h"

#include <algorithm>

namespace parallax
{
TrackerDriver::~TrackerDriver() = default;

TrackerSpec TrackerSpec::parse(const std::string& text)
{
  TrackerSpec spec;
  spec.Text = text;
  const std::size_t colon = text.find(':');
  const std::size_t query = text.find('?');
  const std::size_t nameEnd = std::min(colon, query);
  spec.Driver = text.substr(0, nameEnd);
  if (spec.Driver.empty())
  {
    throw Error("tracker '" + text + "'", "expected DRIVER:ARGUMENT (see 'parallax tracker list')");
  }
  if (colon != std::string::npos && colon < query)
  {
    spec.Argument =
      text.substr(colon + 1, query == std::string::npos ? std::string::npos : query - colon - 1);
  }
  if (query != std::string::npos)
  {
    std::string rest = text.substr(query + 1);
    std::size_t start = 0;
    while (start <= rest.size())
    {
      const std::size_t amp = rest.find('&', start);
      const std::string item =
        rest.substr(start, amp == std::string::npos ? std::string::npos : amp - start);
      if (!item.empty())
      {
        const std::size_t eq = item.find('=');
        if (eq == 0)
        {
          throw Error("tracker '" + text + "'", "option '" + item + "' has no name");
        }
        spec.Options[item.substr(0, eq)] = eq == std::string::npos ? "" : item.substr(eq + 1);
      }
      if (amp == std::string::npos)
      {
        break;
      }
      start = amp + 1;
    }
  }
  return spec;
}

std::string TrackerSpec::option(const std::string& key, const std::string& fallback) const
{
  auto it = this->Options.find(key);
  return it == this->Options.end() ? fallback : it->second;
}
} // namespace parallax
