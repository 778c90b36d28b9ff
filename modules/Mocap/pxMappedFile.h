// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxMappedFile_h
#define pxMappedFile_h

#include "ParallaxMocapModule.h"

#include <cstddef>
#include <string>

namespace parallax
{
/**
 * A read-only memory mapping of a whole file (POSIX mmap), so a reader decodes straight from
 * the page cache without first copying the file into a buffer. Throws parallax::Error naming
 * the file when it cannot be opened or mapped. An empty file maps to size() == 0.
 */
class PARALLAXMOCAP_EXPORT MappedFile
{
public:
  explicit MappedFile(const std::string& path);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  const unsigned char* data() const { return this->Data; }
  std::size_t size() const { return this->Size; }
  const std::string& path() const { return this->Path; }
  /**
   * Tell the kernel that [offset, offset + length) was consumed: the pages leave this
   * process's resident set (they stay in the page cache), which keeps peak memory near the
   * size of the decoded data when a large file is read front to back.
   */
  void release(std::size_t offset, std::size_t length) const;

private:
  std::string Path;
  const unsigned char* Data = nullptr;
  std::size_t Size = 0;
};
} // namespace parallax

#endif
