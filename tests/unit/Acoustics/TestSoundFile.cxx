// SPDX-License-Identifier: GPL-3.0-or-later
// WAV/FLAC through libsndfile: round trips and clear errors for bad inputs.
#include "pxAcousticsTestUtilities.h"

#include "pxError.h"
#include "pxSoundFile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

using parallax::SoundBuffer;
using parallax::SoundFile;

namespace
{
std::string errorOf(const std::string& path)
{
  try
  {
    SoundFile::read(path);
  }
  catch (const parallax::Error& e)
  {
    return e.what();
  }
  return "";
}
}

TEST(SoundFile, RoundTrips)
{
  SoundBuffer s;
  s.SampleRate = 44100;
  s.Channels.assign(2, std::vector<float>(1000));
  for (int i = 0; i < 1000; ++i)
  {
    s.Channels[0][i] = static_cast<float>(0.5 * std::sin(0.01 * i));
    s.Channels[1][i] = static_cast<float>(-0.25 * std::cos(0.03 * i));
  }
  const std::string wav = parallax::test::outputPath("roundtrip.wav");
  SoundFile::write(wav, s);
  const SoundBuffer w = SoundFile::read(wav);
  EXPECT_EQ(w.SampleRate, 44100);
  ASSERT_EQ(w.Channels.size(), 2u);
  ASSERT_EQ(w.frames(), 1000u);
  EXPECT_EQ(w.Channels[1][123], s.Channels[1][123]); // 32-bit float: exact
  const std::string flac = parallax::test::outputPath("roundtrip.flac");
  s.Channels[0][10] = 1.5f;
  std::size_t clipped = 0;
  SoundFile::write(flac, s, &clipped);
  EXPECT_EQ(clipped, 1u);
  const SoundBuffer f = SoundFile::read(flac);
  EXPECT_NEAR(f.Channels[0][500], s.Channels[0][500], 1.0 / (1 << 22)); // 24-bit
  EXPECT_NEAR(f.Channels[0][10], 1.0, 1e-6);
  EXPECT_NEAR(w.mono()[7], 0.5 * (s.Channels[0][7] + s.Channels[1][7]), 1e-7);
}

TEST(SoundFile, BadInputs)
{
  EXPECT_NE(errorOf("/no/such.wav").find("/no/such.wav: no such file"), std::string::npos);
  const std::string junk = parallax::test::outputPath("junk.wav");
  std::ofstream(junk) << "RIFF but not really a wave file";
  EXPECT_NE(errorOf(junk).find("junk.wav: not a readable sound file"), std::string::npos)
    << errorOf(junk);
  // A valid header with no samples.
  SoundBuffer one;
  one.SampleRate = 8000;
  one.Channels.assign(1, std::vector<float>(1, 0.0f));
  const std::string empty = parallax::test::outputPath("empty.wav");
  SoundFile::write(empty, one);
  {
    // Cut the data chunk off: keep the 44-byte-ish header only.
    std::ifstream in(empty, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    in.close();
    std::ofstream out(empty, std::ios::binary | std::ios::trunc);
    out << bytes.substr(0, bytes.size() - 4);
  }
  EXPECT_FALSE(errorOf(empty).empty());
  EXPECT_NE(errorOf(empty).find("empty.wav: "), std::string::npos);

  SoundBuffer none;
  none.SampleRate = 48000;
  EXPECT_THROW(SoundFile::write(parallax::test::outputPath("none.wav"), none), parallax::Error);
  EXPECT_THROW(SoundFile::write(parallax::test::outputPath("x.mp3"), one), parallax::Error);
}
