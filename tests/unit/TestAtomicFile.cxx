// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxAtomicFile.h"
#include "pxError.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <sys/stat.h>

namespace fs = std::filesystem;

namespace
{
std::string slurp(const fs::path& p)
{
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path tempDir()
{
  fs::path dir = fs::temp_directory_path() /
                 ("px-atomic-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                   "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}
} // namespace

TEST(AtomicFile, ReplacesContent)
{
  const fs::path dir = tempDir();
  const fs::path file = dir / "scene.parallax.json";
  parallax::writeTextAtomically(file.string(), "first");
  parallax::writeTextAtomically(file.string(), "second");
  EXPECT_EQ(slurp(file), "second");
  // No temporary files are left behind.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  fs::remove_all(dir);
}

TEST(AtomicFile, KeepsTheOldModeAndUsesTheUmaskForNewFiles)
{
  const fs::path dir = tempDir();
  const fs::path file = dir / "new.txt";
  parallax::writeTextAtomically(file.string(), "x");
  const mode_t mask = ::umask(0);
  ::umask(mask);
  EXPECT_EQ(static_cast<mode_t>(fs::status(file).permissions()), 0666 & ~mask)
    << "a new file gets 0666 minus the umask, not mkstemp's 0600";
  fs::permissions(file, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  parallax::writeTextAtomically(file.string(), "y");
  EXPECT_EQ(fs::status(file).permissions(),
    fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  fs::remove_all(dir);
}

TEST(AtomicFile, FailedWriteKeepsOldFile)
{
  const fs::path dir = tempDir();
  const fs::path file = dir / "keep.txt";
  parallax::writeTextAtomically(file.string(), "precious");
  EXPECT_THROW(parallax::writeFileAtomically(file.string(),
                 [](const std::string& temp)
                 {
                   std::ofstream(temp) << "half";
                   throw std::runtime_error("disk full");
                 }),
    parallax::Error);
  EXPECT_EQ(slurp(file), "precious");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  fs::remove_all(dir);
}

TEST(AtomicFile, MissingFolderIsAnError)
{
  try
  {
    parallax::writeTextAtomically("/nonexistent-folder-px/x.txt", "x");
    FAIL() << "expected an error";
  }
  catch (const parallax::Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos);
  }
}
