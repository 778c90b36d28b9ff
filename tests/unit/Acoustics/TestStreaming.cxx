// SPDX-License-Identifier: GPL-3.0-or-later
// Real-time path: the block renderer that the sound card's callback pulls gives the offline
// renderer's samples; a live head pose takes over from the scripted one; PortAudio output
// says clearly when there is no device; and through ALSA's file plugin (a configured
// "parallax_test" device, run by the ctest test acoustics.alsa_file_device) the stream
// callback runs and the device receives exactly the offline samples.
#include "pxAcousticsTestUtilities.h"

#include "pxAudioOutput.h"
#include "pxError.h"
#include "pxHrtfLookup.h"
#include "pxOfflineRenderer.h"
#include "pxSoundScene.h"
#include "pxStreamingRenderer.h"
#include "pxTrackedCrosstalk.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <random>

using parallax::StreamingRenderer;
using parallax::Transform;
using parallax::Vec3;

namespace
{
parallax::SoundScene orbitScene()
{
  auto s = parallax::SoundScene::parse(R"({"sample_rate": 48000, "duration": 0.5,
      "listener": {"keyframes": [{"time": 0, "position": [0, 1.6, 0], "yaw": 0},
                                 {"time": 0.5, "position": [0.02, 1.6, 0], "yaw": 20}]},
      "sources": [
        {"signal": {"type": "noise", "level_db": -20}, "position": [0, 1.6, 0],
         "orbit": {"radius": 1.5, "period": 0.5}},
        {"signal": {"type": "sine", "frequency": 500}, "position": [1, 1.6, -1],
         "directivity": {"pattern": "cardioid", "axis": [-1, 0, 1]}}]})",
    "orbit.json",
    "");
  return s;
}

std::unique_ptr<StreamingRenderer> stream(bool ctc)
{
  return orbitScene().stream(ctc, {});
}
}

TEST(Streaming, BlocksEqualTheOfflineRender)
{
  PX_REQUIRE_KEMAR(0);
  for (bool ctc : { false, true })
  {
    const parallax::SoundBuffer offline = orbitScene().render(ctc, {}, nullptr);
    auto r = stream(ctc);
    ASSERT_EQ(offline.frames(), r->frames());
    EXPECT_EQ(r->latency(), ctc ? 2048 : 0);
    const int b = r->blockSize();
    std::vector<float> l(static_cast<std::size_t>(b)), rr(static_cast<std::size_t>(b));
    std::vector<float> left, right;
    while (!r->finished())
    {
      r->next(l.data(), rr.data());
      left.insert(left.end(), l.begin(), l.end());
      right.insert(right.end(), rr.begin(), rr.end());
    }
    ASSERT_GE(left.size(), offline.frames() + static_cast<std::size_t>(r->latency()));
    double peak = 0, maxDiff = 0;
    for (std::size_t i = 0; i < offline.frames(); ++i)
    {
      const std::size_t k = i + static_cast<std::size_t>(r->latency());
      peak = std::max(peak, static_cast<double>(std::abs(offline.Channels[0][i])));
      maxDiff = std::max({ maxDiff,
        static_cast<double>(std::abs(left[k] - offline.Channels[0][i])),
        static_cast<double>(std::abs(right[k] - offline.Channels[1][i])) });
    }
    EXPECT_GT(peak, 1e-3) << "silent render";
    EXPECT_EQ(maxDiff, 0.0) << (ctc ? "loudspeakers" : "headphones");
    if (ctc)
    {
      ASSERT_NE(r->crosstalk(), nullptr);
      // The head turned 20 degrees and moved 2 cm: the filters were redesigned on the way.
      EXPECT_GT(r->crosstalk()->designs(), 20);
      EXPECT_NEAR(r->crosstalk()->designedFor().HeadYaw, 20.0, 0.3);
    }
  }
}

TEST(Streaming, LiveHeadReplacesTheScriptedOne)
{
  PX_REQUIRE_KEMAR(0);
  auto s = parallax::SoundScene::parse(
    R"({"sample_rate": 44100, "duration": 0.3, "sources": [
      {"signal": {"type": "noise"}, "position": [-2, 0, 0]}]})",
    "s.json",
    "");
  auto r = s.stream(false, {});
  const int b = r->blockSize();
  std::vector<float> l(static_cast<std::size_t>(b)), rr(static_cast<std::size_t>(b));
  auto energies = [&](int blocks)
  {
    double el = 0, er = 0;
    for (int k = 0; k < blocks; ++k)
    {
      r->next(l.data(), rr.data());
      for (int i = 0; i < b; ++i)
      {
        el += l[static_cast<std::size_t>(i)] * l[static_cast<std::size_t>(i)];
        er += rr[static_cast<std::size_t>(i)] * rr[static_cast<std::size_t>(i)];
      }
    }
    return std::pair<double, double>(el, er);
  };
  // The source at -x is on the listener's left.
  auto [l0, r0] = energies(20);
  EXPECT_GT(l0, 4 * r0);
  // Turned 180 degrees (live pose): now it is on the right.
  r->setLiveHead(Transform::rotation(180, { 0, 1, 0 }));
  energies(4); // the crossfade and the delay line settle
  auto [l1, r1] = energies(20);
  EXPECT_GT(r1, 4 * l1);
  EXPECT_TRUE(r->lastHead().isApprox(Transform::rotation(180, { 0, 1, 0 }), 1e-12));
  r->clearLiveHead();
  energies(4);
  auto [l2, r2] = energies(20);
  EXPECT_GT(l2, 4 * r2);
}

TEST(AudioOutput, NoDeviceOrUnknownDeviceIsAClearError)
{
  if (std::getenv("PARALLAX_ALSA_TEST_RAW"))
  {
    GTEST_SKIP() << "the ALSA test device is configured in this run";
  }
  const auto devices = parallax::AudioOutput::outputDevices();
  parallax::AudioOutput::Options o;
  auto fill = [](float* l, float* r, int n)
  {
    std::fill(l, l + n, 0.0f);
    std::fill(r, r + n, 0.0f);
    return false;
  };
  o.Device = "parallax-no-such-device";
  try
  {
    parallax::AudioOutput out(o, fill);
    FAIL() << "opened a device that does not exist";
  }
  catch (const parallax::Error& e)
  {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("audio output: ", 0), 0u) << what;
    EXPECT_TRUE(
      what.find("no output device matches 'parallax-no-such-device'") != std::string::npos ||
      what.find("no sound output device") != std::string::npos)
      << what;
  }
  if (!devices.empty())
  {
    GTEST_SKIP() << "this machine has " << devices.size()
                 << " sound output device(s): the no-device case is not testable here";
  }
  o.Device.clear();
  try
  {
    parallax::AudioOutput out(o, fill);
    FAIL() << "opened a default device although PortAudio lists none";
  }
  catch (const parallax::Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("no sound output device"), std::string::npos) << e.what();
  }
}

TEST(AudioOutput, AlsaFileDeviceReceivesTheOfflineSamples)
{
  const char* raw = std::getenv("PARALLAX_ALSA_TEST_RAW");
  if (!raw)
  {
    GTEST_SKIP() << "run by the ctest test acoustics.alsa_file_device (ALSA_CONFIG_PATH with the "
                    "parallax_test file device)";
  }
  PX_REQUIRE_KEMAR(0);
  std::remove(raw);
  const parallax::SoundBuffer offline = orbitScene().render(false, {}, nullptr);
  std::shared_ptr<StreamingRenderer> r = stream(false);
  const std::size_t total = r->frames();
  parallax::AudioOutput::Options o;
  o.Device = "parallax_test";
  o.SampleRate = r->sampleRate();
  o.BlockSize = r->blockSize();
  long long calls = 0;
  parallax::AudioOutput out(o,
    [r, total, &calls](float* l, float* rr, int n)
    {
      EXPECT_EQ(n, 128);
      ++calls;
      r->next(l, rr);
      return r->position() < total;
    });
  EXPECT_EQ(out.info().Device, "parallax_test");
  EXPECT_EQ(out.info().HostApi, "ALSA");
  EXPECT_EQ(out.info().BlockSize, 128);
  EXPECT_DOUBLE_EQ(out.info().SampleRate, 48000);
  EXPECT_GT(out.info().OutputLatency, 0.0);
  EXPECT_EQ(out.info().InputLatency, 0.0);
  EXPECT_NE(out.info().text().find("output latency"), std::string::npos);
  out.start();
  EXPECT_TRUE(out.wait({}, 10.0));
  const long long blocks = static_cast<long long>((total + 127) / 128);
  EXPECT_EQ(out.blocks(), blocks);
  EXPECT_EQ(calls, blocks);

  // The file plugin wrote what the device received: interleaved float32, after PortAudio's
  // priming silence.
  std::ifstream in(raw, std::ios::binary);
  ASSERT_TRUE(in) << raw << " was not written";
  std::vector<float> data;
  float v[2];
  while (in.read(reinterpret_cast<char*>(v), sizeof v))
  {
    data.push_back(v[0]);
    data.push_back(v[1]);
  }
  const std::size_t frames = data.size() / 2;
  ASSERT_GE(frames, static_cast<std::size_t>(blocks) * 128);
  const std::size_t lead = frames - static_cast<std::size_t>(blocks) * 128;
  for (std::size_t i = 0; i < 2 * lead; ++i)
  {
    ASSERT_EQ(data[i], 0.0f) << "priming frame " << i / 2 << " is not silent";
  }
  double maxDiff = 0;
  for (std::size_t i = 0; i < offline.frames(); ++i)
  {
    maxDiff = std::max({ maxDiff,
      static_cast<double>(std::abs(data[2 * (lead + i)] - offline.Channels[0][i])),
      static_cast<double>(std::abs(data[2 * (lead + i) + 1] - offline.Channels[1][i])) });
  }
  EXPECT_EQ(maxDiff, 0.0);
}
