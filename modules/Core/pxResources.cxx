// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxResources.h"

#include "pxError.h"

#include <cstdlib>
#include <filesystem>
#include <vector>

#ifndef PARALLAX_VERSION
#define PARALLAX_VERSION "0.0.0"
#endif
#ifndef PARALLAX_SOURCE_DATA_DIR
#define PARALLAX_SOURCE_DATA_DIR ""
#endif

namespace parallax
{
const char* version()
{
  return PARALLAX_VERSION;
}

std::string executableDir()
{
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : exe.parent_path().string();
}

std::string findDataFile(const std::string& relative)
{
  namespace fs = std::filesystem;
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("PARALLAX_DATA_DIR"))
  {
    candidates.emplace_back(fs::path(env) / relative);
  }
  const fs::path exeDir = executableDir();
  candidates.push_back(exeDir / ".." / "share" / "parallax" / relative);
  if (*PARALLAX_SOURCE_DATA_DIR)
  {
    candidates.push_back(fs::path(PARALLAX_SOURCE_DATA_DIR) / relative);
  }
  std::string looked;
  for (const auto& c : candidates)
  {
    std::error_code ec;
    if (fs::exists(c, ec))
    {
      return fs::weakly_canonical(c, ec).string();
    }
    looked += (looked.empty() ? "" : ", ") + c.lexically_normal().string();
  }
  throw Error(relative, "bundled data file not found (looked in " + looked + ")");
}

std::string demoScenePath()
{
  return findDataFile("demo/demo.parallax.json");
}
} // namespace parallax
