// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxMappedFile.h"

#include "pxError.h"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace parallax
{
MappedFile::MappedFile(const std::string& path)
  : Path(path)
{
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0)
  {
    const int code = errno;
    throw Error(
      path, code == ENOENT ? "no such file" : std::string("cannot open: ") + std::strerror(code));
  }
  struct stat info
  {
  };
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode))
  {
    ::close(fd);
    throw Error(path, "not a regular file");
  }
  this->Size = static_cast<std::size_t>(info.st_size);
  if (this->Size > 0)
  {
    void* mapped = ::mmap(nullptr, this->Size, PROT_READ, MAP_PRIVATE, fd, 0);
    if (mapped == MAP_FAILED)
    {
      const int code = errno;
      ::close(fd);
      throw Error(path, std::string("cannot map the file: ") + std::strerror(code));
    }
    ::madvise(mapped, this->Size, MADV_SEQUENTIAL);
    ::madvise(mapped, this->Size, MADV_WILLNEED);
    this->Data = static_cast<const unsigned char*>(mapped);
  }
  ::close(fd);
}

MappedFile::~MappedFile()
{
  if (this->Data)
  {
    ::munmap(const_cast<unsigned char*>(this->Data), this->Size);
  }
}

void MappedFile::release(std::size_t offset, std::size_t length) const
{
  if (!this->Data || offset >= this->Size)
  {
    return;
  }
  const auto page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
  std::size_t begin = (offset + page - 1) / page * page;
  std::size_t end = offset + length < this->Size ? (offset + length) / page * page : this->Size;
  if (end > begin)
  {
    ::madvise(const_cast<unsigned char*>(this->Data) + begin, end - begin, MADV_DONTNEED);
  }
}
} // namespace parallax
