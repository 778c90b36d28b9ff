// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxAtomicFile.h"

#include "pxError.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace parallax
{
namespace
{
void syncFile(const std::string& path)
{
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd >= 0)
  {
    ::fsync(fd);
    ::close(fd);
  }
}
} // namespace

void writeFileAtomically(const std::string& path,
  const std::function<void(const std::string& tempPath)>& write)
{
  namespace fs = std::filesystem;
  const fs::path target(path);
  fs::path dir = target.parent_path();
  if (dir.empty())
  {
    dir = ".";
  }
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
  {
    throw Error(path, "the folder " + dir.string() + " does not exist");
  }
  if (fs::is_directory(target, ec))
  {
    throw Error(path, "is a directory");
  }
  // mkstemp gives a unique name in the target's folder; the extension is kept so writers
  // that look at it (PNG, VTK) still work.
  std::string pattern = (dir / ("." + target.filename().string() + ".tmpXXXXXX")).string();
  const int fd = ::mkstemp(pattern.data());
  if (fd < 0)
  {
    throw Error(path, std::string("cannot create a temporary file: ") + std::strerror(errno));
  }
  ::close(fd);
  const std::string temp = pattern + target.extension().string();
  fs::rename(pattern, temp, ec);
  const std::string& tempPath = ec ? pattern : temp;
  try
  {
    write(tempPath);
    if (!fs::exists(tempPath) || (fs::file_size(tempPath, ec) == 0 && !ec))
    {
      throw Error(path, "nothing was written");
    }
  }
  catch (const Error&)
  {
    fs::remove(tempPath, ec);
    throw;
  }
  catch (const std::exception& e)
  {
    fs::remove(tempPath, ec);
    throw Error(path, e.what());
  }
  // mkstemp creates the file with mode 0600: give it the old file's mode, or the usual
  // 0666 minus the umask for a new file, as an ordinary open() would.
  struct stat old;
  mode_t mode = 0;
  if (::stat(path.c_str(), &old) == 0)
  {
    mode = old.st_mode & 07777;
  }
  else
  {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode = 0666 & ~mask;
  }
  ::chmod(tempPath.c_str(), mode);
  syncFile(tempPath);
  if (std::rename(tempPath.c_str(), path.c_str()) != 0)
  {
    const std::string reason = std::strerror(errno);
    fs::remove(tempPath, ec);
    throw Error(path, "cannot replace the file: " + reason);
  }
}

void writeTextAtomically(const std::string& path, const std::string& content)
{
  writeFileAtomically(path,
    [&](const std::string& temp)
    {
      std::ofstream out(temp, std::ios::binary | std::ios::trunc);
      out << content;
      out.flush();
      if (!out)
      {
        throw Error(path, "writing failed (disk full?)");
      }
    });
}
} // namespace parallax
