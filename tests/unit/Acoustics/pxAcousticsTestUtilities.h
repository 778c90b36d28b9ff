// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxAcousticsTestUtilities_h
#define pxAcousticsTestUtilities_h

#include "pxHrtfSet.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <string>

namespace parallax::test
{
/** The KEMAR set at rate (0 = the file's), loaded once per rate; nullptr when absent. */
inline const HrtfSet* kemar(double rate = 0)
{
  static std::unique_ptr<HrtfSet> native, r48;
  auto& slot = rate == 48000 ? r48 : native;
  if (!slot && std::filesystem::exists(PARALLAX_KEMAR_SOFA))
  {
    slot = std::make_unique<HrtfSet>(HrtfSet::load(PARALLAX_KEMAR_SOFA, rate));
  }
  return slot.get();
}

inline std::string outputPath(const std::string& name)
{
  std::filesystem::create_directories(PARALLAX_TEST_OUTPUT_DIR "/acoustics");
  return std::string(PARALLAX_TEST_OUTPUT_DIR "/acoustics/") + name;
}
}

#define PX_REQUIRE_KEMAR(rate)                                                                     \
  const parallax::HrtfSet* kemarSet = parallax::test::kemar(rate);                                 \
  if (!kemarSet)                                                                                   \
  {                                                                                                \
    GTEST_SKIP() << PARALLAX_KEMAR_SOFA " is absent (Debian package libmysofa1)";                  \
  }

#endif
