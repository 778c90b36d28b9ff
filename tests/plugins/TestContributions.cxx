// SPDX-License-Identifier: GPL-3.0-or-later
// The newer contribution kinds: render passes, tracker drivers, sound sources; their
// registries, the built-ins and the example plugin's entries loaded through PluginManager.
#include "pxError.h"
#include "pxFilterRegistry.h"
#include "pxHeadlessRenderer.h"
#include "pxImageComparison.h"
#include "pxPluginManager.h"
#include "pxReaderRegistry.h"
#include "pxRenderPassRegistry.h"
#include "pxScene.h"
#include "pxSceneChoices.h"
#include "pxSceneFile.h"
#include "pxStereoMode.h"
#ifdef PARALLAX_HAVE_ACOUSTICS
#include "pxSoundScene.h"
#include "pxSoundSourceRegistry.h"
#endif
#include "pxTrackerDriverCsv.h"
#include "pxTrackerDriverOpenTrack.h"
#include "pxTrackerDriverRegistry.h"

#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <set>

using namespace parallax;

namespace
{
/** The example plugin, loaded once into the process-wide registries. */
void loadExamplePlugin()
{
  static bool loaded = []
  {
    static PluginManager manager(ReaderRegistry::instance(), FilterRegistry::instance());
    manager.addSearchPath(PARALLAX_PLUGIN_BUILD_DIR);
    manager.scan();
    manager.loadAll();
    for (const auto& r : manager.plugins())
    {
      if (r.Name == "example")
      {
        EXPECT_EQ(r.Status, PluginRecord::State::Loaded) << r.Error;
        EXPECT_EQ(r.RenderPasses, std::vector<std::string>{ "example_posterize" });
        EXPECT_EQ(r.TrackerDrivers, std::vector<std::string>{ "example_circle" });
#ifdef PARALLAX_HAVE_ACOUSTICS
        EXPECT_EQ(r.SoundSources, std::vector<std::string>{ "example_chirp" });
#endif
        return true;
      }
    }
    ADD_FAILURE() << "the example plugin is not in " << PARALLAX_PLUGIN_BUILD_DIR;
    return false;
  }();
  ASSERT_TRUE(loaded);
}

/** A red sphere on a white background, lit by the headlight. */
Scene sphereScene()
{
  Scene s;
  s.Name = "sphere";
  s.Back.Gradient = false;
  s.Back.Bottom = s.Back.Top = { 1, 1, 1 };
  Node n;
  n.Name = "ball";
  n.Object.Type = ObjectSpec::Kind::Source;
  n.Object.Source = "sphere";
  n.Object.Params["radius"] = { 0.5 };
  n.Object.Params["theta_resolution"] = { 32 };
  n.Object.Params["phi_resolution"] = { 16 };
  n.Look.Color = { 0.8, 0.3, 0.2 };
  s.add(n);
  CameraSpec cam;
  cam.Position = { 0, 0, 3 };
  s.Camera = cam;
  return s;
}

RenderOptions withPass(const std::string& pass)
{
  RenderOptions o;
  o.Width = 160;
  o.Height = 120;
  o.Pass = pass;
  return o;
}

const unsigned char* pixel(vtkImageData* image, int x, int y)
{
  return static_cast<unsigned char*>(image->GetScalarPointer(x, y, 0));
}

std::set<int> channelValues(vtkImageData* image)
{
  auto* px = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  std::set<int> values;
  for (vtkIdType i = 0; i < px->GetNumberOfValues(); ++i)
  {
    values.insert(px->GetValue(i));
  }
  return values;
}

std::string writeFile(const std::string& name, const std::string& text)
{
  const std::string path = std::string(PARALLAX_TEST_OUTPUT_DIR) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

/** Send one UDP datagram to 127.0.0.1:port. */
void sendDatagram(int port, const void* data, std::size_t size)
{
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(static_cast<std::uint16_t>(port));
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::sendto(fd, data, size, 0, reinterpret_cast<sockaddr*>(&to), sizeof to),
    static_cast<ssize_t>(size));
  ::close(fd);
}

void sendPose(int port, const double (&v)[6])
{
  unsigned char bytes[48];
  for (int k = 0; k < 6; ++k)
  {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v[k], 8);
    for (int b = 0; b < 8; ++b)
    {
      bytes[8 * k + b] = static_cast<unsigned char>(bits >> (8 * b)); // little-endian
    }
  }
  sendDatagram(port, bytes, sizeof bytes);
}
} // namespace

// ---------------------------------------------------------------------------------------------
// Render passes

TEST(RenderPasses, BuiltinsAreRegistered)
{
  const auto& r = RenderPassRegistry::instance();
  for (const char* name :
    { "default", "sobel", "blur", "ssao", "edl", "fxaa", "tone-mapping", "depth-of-field", "ssaa" })
  {
    const RenderPassEntry* e = r.find(name);
    ASSERT_NE(e, nullptr) << name;
    EXPECT_EQ(e->Provider, "built-in");
    EXPECT_FALSE(e->Label.empty());
  }
}

TEST(RenderPasses, UnknownNameListsTheKnownOnes)
{
  try
  {
    RenderPassRegistry::instance().create("no-such-pass", nullptr);
    FAIL() << "no error";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("unknown render pass 'no-such-pass' (known: default, "
                                         "sobel"),
      std::string::npos)
      << e.what();
  }
}

TEST(RenderPasses, DefaultPassIsThePlainImageAndSobelFindsOnlyTheOutline)
{
  HeadlessRenderer renderer;
  const Scene scene = sphereScene();
  auto plain = renderer.render(scene, withPass(""));
  auto steps = renderer.render(scene, withPass("default"));
  EXPECT_EQ(ImageComparison::difference(plain, steps), 0.0);
  // White background, so the plain corner is white; the gradient of a constant is 0.
  EXPECT_EQ(pixel(plain, 2, 2)[0], 255);
  auto edges = renderer.render(scene, withPass("sobel"));
  EXPECT_LT(pixel(edges, 2, 2)[0], 8) << "flat background must have no gradient";
  EXPECT_LT(pixel(edges, 2, 2)[1], 8);
  // Along the middle row, the silhouette is the brightest place.
  int brightest = 0, at = 0;
  for (int x = 0; x < 160; ++x)
  {
    const unsigned char* p = pixel(edges, x, 60);
    const int v = p[0] + p[1] + p[2];
    if (v > brightest)
    {
      brightest = v;
      at = x;
    }
  }
  EXPECT_GT(brightest, 200);
  // The sphere (radius 0.5 at distance 3, 30 degree view angle) spans about
  // 120 * 0.5 / (3 tan 15 deg) = 74.6 pixels: its edge lies about 43 pixels from the centre.
  const double half = 60.0 * 0.5 / std::sqrt(3.0 * 3.0 - 0.25) / std::tan(15.0 * 3.14159265 / 180);
  EXPECT_NEAR(std::abs(at - 80), half, 3.0);
}

TEST(RenderPasses, EveryBuiltinRenders)
{
  HeadlessRenderer renderer;
  const Scene scene = sphereScene();
  auto plain = renderer.render(scene, withPass(""));
  for (const auto& e : RenderPassRegistry::instance().entries())
  {
    if (e.Provider != "built-in")
    {
      continue;
    }
    auto image = renderer.render(scene, withPass(e.Name));
    int dims[3];
    image->GetDimensions(dims);
    EXPECT_EQ(dims[0], 160) << e.Name;
    // Each is an effect on the scene, not a blank frame: the centre stays the sphere's red.
    const unsigned char* c = pixel(image, 80, 60);
    if (e.Name != "sobel")
    {
      EXPECT_GT(c[0], c[2]) << e.Name << ": the sphere is gone";
    }
  }
}

TEST(RenderPasses, ExamplePluginPosterizesToFourLevels)
{
  loadExamplePlugin();
  const RenderPassEntry* e = RenderPassRegistry::instance().find("example_posterize");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->Provider, "example");
  HeadlessRenderer renderer;
  auto plain = renderer.render(sphereScene(), withPass(""));
  auto image = renderer.render(sphereScene(), withPass("example_posterize"));
  // The plain render has a smooth gradient; posterised, each channel is k * 255 / 3.
  EXPECT_GT(channelValues(plain).size(), 20u);
  for (int v : channelValues(image))
  {
    EXPECT_TRUE(v == 0 || v == 85 || v == 170 || v == 255) << "channel value " << v;
  }
  // Each posterised channel is the plain one rounded to the nearest level.
  for (int x = 10; x < 160; x += 37)
  {
    for (int y = 7; y < 120; y += 29)
    {
      for (int c = 0; c < 3; ++c)
      {
        const int p = pixel(plain, x, y)[c];
        const int expected = static_cast<int>(std::floor(p / 255.0 * 3.0 + 0.5)) * 85;
        const int got = pixel(image, x, y)[c];
        // A value right at a rounding boundary may go either way.
        if (std::fabs(p / 255.0 * 3.0 - std::floor(p / 255.0 * 3.0) - 0.5) > 0.02)
        {
          EXPECT_EQ(got, expected)
            << "pixel " << x << "," << y << " channel " << c << " from " << p;
        }
      }
    }
  }
  const auto cmp = ImageComparison::compare(image, "example_posterize_160x120");
  EXPECT_TRUE(cmp.Passed) << cmp.Message;
}

// ---------------------------------------------------------------------------------------------
// Render passes in viewer-centred stereo: the named pass draws each eye (vtkPxStereoPass's eye
// pass around its eye scene pass).

namespace
{
/** One 0.52 x 0.32 m monitor seen from an off-centre head: both eyes' frusta are asymmetric. */
ViewerOptions stereoOptions(StereoMode mode, const std::string& pass)
{
  ViewerOptions o;
  o.Display.Name = "test monitor";
  Screen screen;
  screen.Name = "front";
  screen.PixelsX = 160;
  screen.PixelsY = 100;
  o.Display.Screens = { screen };
  o.Head.Position = { 0.05, 0.02, 0.6 };
  o.Mode = mode;
  o.EyeWidth = 160;
  o.EyeHeight = 100;
  o.Pass = pass;
  return o;
}

vtkSmartPointer<vtkImageData> renderStereo(HeadlessRenderer& renderer,
  StereoMode mode,
  const std::string& pass)
{
  const auto images = renderer.renderViewerCentred(sphereScene(), stereoOptions(mode, pass));
  EXPECT_EQ(images.size(), 1u);
  EXPECT_TRUE(images.front().Skipped.empty()) << images.front().Skipped;
  return images.front().Image;
}

/**
 * Pixels of `image` (in the columns [x0, x1)) whose channels are not `plain`'s rounded to
 * four levels (k * 85), leaving out values within 2 % of a rounding boundary.
 */
int notPosterisedOf(vtkImageData* plain, vtkImageData* image, int x0, int x1)
{
  int dims[3];
  plain->GetDimensions(dims);
  int wrong = 0;
  for (int y = 0; y < dims[1]; ++y)
  {
    for (int x = x0; x < x1; ++x)
    {
      for (int c = 0; c < 3; ++c)
      {
        const double level = pixel(plain, x, y)[c] / 255.0 * 3.0;
        if (std::fabs(level - std::floor(level) - 0.5) <= 0.02)
        {
          continue;
        }
        const int expected = static_cast<int>(std::floor(level + 0.5)) * 85;
        if (pixel(image, x, y)[c] != expected)
        {
          ++wrong;
        }
      }
    }
  }
  return wrong;
}

/** Pixels that differ between the columns [x0, x0 + w) of a and [x1, x1 + w) of b. */
int differingColumns(vtkImageData* a, int x0, vtkImageData* b, int x1, int w)
{
  int dims[3];
  a->GetDimensions(dims);
  int differ = 0;
  for (int y = 0; y < dims[1]; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      if (std::memcmp(pixel(a, x0 + x, y), pixel(b, x1 + x, y), 3) != 0)
      {
        ++differ;
      }
    }
  }
  return differ;
}
} // namespace

TEST(RenderPasses, StereoPosterisesEachEyeSideBySide)
{
  loadExamplePlugin();
  HeadlessRenderer renderer;
  auto plain = renderStereo(renderer, StereoMode::SideBySide, "");
  auto posterised = renderStereo(renderer, StereoMode::SideBySide, "example_posterize");
  int dims[3];
  posterised->GetDimensions(dims);
  ASSERT_EQ(dims[0], 320);
  ASSERT_EQ(dims[1], 100);
  // The two eyes see different images (parallax), so each half is checked on its own.
  EXPECT_GT(differingColumns(plain, 0, plain, 160, 160), 50);
  EXPECT_GT(channelValues(plain).size(), 20u);
  for (int v : channelValues(posterised))
  {
    EXPECT_TRUE(v == 0 || v == 85 || v == 170 || v == 255) << "channel value " << v;
  }
  // Per eye, the pass applied to that eye's plain image: the same frustum, only rounded. (The
  // pass renders the eye through a copy of the camera; without the eye scene pass the copy
  // loses the off-axis projection and the image is another view.)
  EXPECT_EQ(notPosterisedOf(plain, posterised, 0, 160), 0) << "left eye";
  EXPECT_EQ(notPosterisedOf(plain, posterised, 160, 320), 0) << "right eye";
  // And the left half is the left eye alone, posterised.
  auto left = renderStereo(renderer, StereoMode::Left, "example_posterize");
  EXPECT_EQ(differingColumns(left, 0, posterised, 0, 160), 0);
}

TEST(RenderPasses, StereoPosterisesBothEyesOfTheAnaglyph)
{
  // The anaglyph renders the left eye into a texture and composites: the pass runs there too.
  loadExamplePlugin();
  HeadlessRenderer renderer;
  auto plain = renderStereo(renderer, StereoMode::AnaglyphRedCyan, "");
  auto posterised = renderStereo(renderer, StereoMode::AnaglyphRedCyan, "example_posterize");
  for (int v : channelValues(posterised))
  {
    EXPECT_TRUE(v == 0 || v == 85 || v == 170 || v == 255) << "channel value " << v;
  }
  EXPECT_EQ(notPosterisedOf(plain, posterised, 0, 160), 0);
}

TEST(RenderPasses, StereoDefaultPassIsThePlainStereoAndSobelOutlines)
{
  HeadlessRenderer renderer;
  auto plain = renderStereo(renderer, StereoMode::TopBottom, "");
  auto steps = renderStereo(renderer, StereoMode::TopBottom, "default");
  EXPECT_EQ(ImageComparison::difference(plain, steps), 0.0);
  auto edges = renderStereo(renderer, StereoMode::Mono, "sobel");
  auto mono = renderStereo(renderer, StereoMode::Mono, "");
  EXPECT_EQ(pixel(mono, 2, 2)[0], 255) << "white background";
  EXPECT_LT(pixel(edges, 2, 2)[0], 8) << "flat background must have no gradient";
  // Along the middle row the brightest edge pixel is where the plain image leaves the white
  // background (Sobel renders into a framebuffer one pixel larger on each side: the eye's
  // frustum is widened to match, so the outline stays in place).
  int brightest = 0, at = -1, firstSphere = -1;
  for (int x = 0; x < 80; ++x)
  {
    const unsigned char* p = pixel(edges, x, 50);
    if (p[0] + p[1] + p[2] > brightest)
    {
      brightest = p[0] + p[1] + p[2];
      at = x;
    }
    if (firstSphere < 0 && pixel(mono, x, 50)[2] < 200)
    {
      firstSphere = x;
    }
  }
  ASSERT_GE(firstSphere, 0) << "the sphere is not on the middle row";
  EXPECT_GT(brightest, 200);
  EXPECT_LE(std::abs(at - firstSphere), 1) << "edge at " << at << ", sphere from " << firstSphere;
}

TEST(RenderPasses, StereoUnknownPassIsAnError)
{
  HeadlessRenderer renderer;
  try
  {
    renderer.renderViewerCentred(sphereScene(), stereoOptions(StereoMode::SideBySide, "nope"));
    FAIL() << "no error";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("unknown render pass 'nope'"), std::string::npos)
      << e.what();
  }
}

TEST(SceneChoices, TheSceneRemembersPassAndTracker)
{
  const std::string dir = std::string(PARALLAX_SOURCE_DIR) + "/tests/plugins/data/";
  Scene scene = SceneFile::load(dir + "scene-pass.parallax.json");
  EXPECT_EQ(SceneChoices::renderPass(scene), "example_posterize");
  EXPECT_EQ(SceneChoices::tracker(scene), "csv:head.csv?mode=samples");
  // Changed and saved: read back the same, the section's other keys kept.
  scene.Extensions["extensions"] =
    R"({"render_pass": "sobel", "shading": {"ka": 0.25, "lights": [{"x": 1}]}})";
  SceneChoices::set(scene, SceneChoices::TrackerKey, "opentrack:4242?invert=yaw");
  const std::string path = writeFile("choices.parallax.json", SceneFile::serialize(scene, ""));
  const Scene again = SceneFile::load(path);
  EXPECT_EQ(SceneChoices::renderPass(again), "sobel");
  EXPECT_EQ(SceneChoices::tracker(again), "opentrack:4242?invert=yaw");
  EXPECT_NE(again.Extensions.at("extensions").find("\"ka\":0.25"), std::string::npos)
    << again.Extensions.at("extensions");
  // Cleared: the entries go; an empty section goes too.
  Scene plain = again;
  SceneChoices::set(plain, SceneChoices::RenderPassKey, "");
  EXPECT_EQ(SceneChoices::renderPass(plain), "");
  plain.Extensions["extensions"] = R"({"tracker": "csv:x.csv"})";
  SceneChoices::set(plain, SceneChoices::TrackerKey, "");
  EXPECT_EQ(plain.Extensions.count("extensions"), 0u);
  // Not a string: the JSON path and what is expected.
  plain.Extensions["extensions"] = R"({"render_pass": 3})";
  try
  {
    SceneChoices::renderPass(plain);
    FAIL() << "no error";
  }
  catch (const Error& e)
  {
    EXPECT_NE(
      std::string(e.what()).find("/extensions/render_pass: must be a string"), std::string::npos)
      << e.what();
  }
}

// ---------------------------------------------------------------------------------------------
// Tracker drivers

TEST(Trackers, SpecParsing)
{
  const TrackerSpec s = TrackerSpec::parse("opentrack:127.0.0.1:4242?origin=0,1,2&invert=yaw");
  EXPECT_EQ(s.Driver, "opentrack");
  EXPECT_EQ(s.Argument, "127.0.0.1:4242");
  EXPECT_EQ(s.option("origin"), "0,1,2");
  EXPECT_EQ(s.option("invert"), "yaw");
  EXPECT_EQ(TrackerSpec::parse("example_circle:?count=3").option("count"), "3");
  EXPECT_EQ(TrackerSpec::parse("csv:/a/b.csv").Argument, "/a/b.csv");
  EXPECT_THROW(TrackerSpec::parse(":4242"), Error);
  EXPECT_THROW(TrackerDriverRegistry::instance().open("nosuch:1"), Error);
}

TEST(Trackers, CsvSamplesModeGivesEachRecordedPose)
{
  const std::string path = writeFile("head-samples.csv",
    "# a short walk\nt,x,y,z,yaw,pitch,roll\n0,0,1.6,0.6,0,0,0\n0.5,0.1,1.6,0.6,10,0,0\n"
    "1.0,0.2,1.5,0.5,20,-5,2\n");
  auto d = TrackerDriverRegistry::instance().open("csv:" + path + "?mode=samples");
  auto a = d->poll(0), b = d->poll(0), c = d->poll(0);
  ASSERT_TRUE(a && b && c);
  EXPECT_DOUBLE_EQ(b->Time, 0.5);
  EXPECT_DOUBLE_EQ(b->Pose.Position[0], 0.1);
  EXPECT_DOUBLE_EQ(c->Pose.Position[2], 0.5);
  EXPECT_DOUBLE_EQ(c->Pose.Pitch, -5);
  EXPECT_DOUBLE_EQ(c->Pose.Roll, 2);
  EXPECT_FALSE(d->poll(0));
  EXPECT_TRUE(d->finished());
}

TEST(Trackers, CsvInterpolationAndErrors)
{
  std::vector<TrackerDriverCsv::Sample> s =
    TrackerDriverCsv::parse("t,x,y,z\n1,0,0,0\n3,2,4,-6\n", "mem");
  const HeadPose mid = TrackerDriverCsv::interpolate(s, 0.5); // t = 1.5: a quarter of the way
  EXPECT_DOUBLE_EQ(mid.Position[0], 0.5);
  EXPECT_DOUBLE_EQ(mid.Position[1], 1.0);
  EXPECT_DOUBLE_EQ(mid.Position[2], -1.5);
  EXPECT_DOUBLE_EQ(TrackerDriverCsv::interpolate(s, 99).Position[1], 4.0);
  auto message = [](const std::string& text)
  {
    try
    {
      TrackerDriverCsv::parse(text, "walk.csv");
    }
    catch (const Error& e)
    {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("t,x,y\n").find("walk.csv: line 1: the header must be"), std::string::npos);
  EXPECT_NE(
    message("t,x,y,z\n0,0,0,0\n0,1,1,1\n").find("line 3: t must increase"), std::string::npos);
  EXPECT_NE(
    message("t,x,y,z\n0,0,0,zz\n").find("line 2: z is not a number ('zz')"), std::string::npos);
  EXPECT_NE(message("t,x,y,z\n0,0,0,0\n").find("at least two samples"), std::string::npos);
  try
  {
    TrackerDriverRegistry::instance().open("csv:/no/such/head.csv");
    FAIL();
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("/no/such/head.csv: cannot open"), std::string::npos);
  }
}

TEST(Trackers, CsvRealtimeIsPacedAndEnds)
{
  const std::string path = writeFile("head-rt.csv", "t,x,y,z\n0,0,0,0\n0.1,1,0,0\n");
  auto d = TrackerDriverRegistry::instance().open("csv:" + path + "?rate=100");
  double last = -1;
  int n = 0;
  while (auto s = d->poll(1.0))
  {
    EXPECT_GT(s->Time, last);
    // x follows t linearly: x = 10 t.
    EXPECT_NEAR(s->Pose.Position[0], 10.0 * s->Time, 1e-9);
    last = s->Time;
    ++n;
  }
  EXPECT_TRUE(d->finished());
  EXPECT_DOUBLE_EQ(last, 0.1);
  EXPECT_GE(n, 2);
  EXPECT_LE(n, 12); // 100 Hz for 0.1 s: about 11 poses
}

TEST(Trackers, OpenTrackUdpPacketsOnLocalhost)
{
  auto d =
    TrackerDriverRegistry::instance().open("opentrack:127.0.0.1:0?origin=0,1.6,0.6&invert=pitch");
  auto* udp = dynamic_cast<TrackerDriverOpenTrack*>(d.get());
  ASSERT_NE(udp, nullptr);
  ASSERT_GT(udp->port(), 0);
  EXPECT_FALSE(d->poll(0.0)) << "nothing sent yet";
  // A datagram of the wrong size and one with a NaN are dropped and described.
  const char junk[40] = {};
  sendDatagram(udp->port(), junk, sizeof junk);
  const double nan[6] = { 0, 0, std::nan(""), 0, 0, 0 };
  sendPose(udp->port(), nan);
  sendPose(udp->port(), { 10.0, -5.0, 20.0, 30.0, 15.0, -4.0 });
  sendPose(udp->port(), { 0.0, 0.0, 0.0, -90.0, 0.0, 0.0 });
  auto a = d->poll(2.0);
  ASSERT_TRUE(a);
  EXPECT_EQ(udp->rejected(), 2);
  EXPECT_NE(d->problem().find("not a finite number"), std::string::npos) << d->problem();
  // Centimetres to metres about the origin; pitch inverted, the others as sent.
  EXPECT_DOUBLE_EQ(a->Pose.Position[0], 0.1);
  EXPECT_DOUBLE_EQ(a->Pose.Position[1], 1.6 - 0.05);
  EXPECT_DOUBLE_EQ(a->Pose.Position[2], 0.6 + 0.2);
  EXPECT_DOUBLE_EQ(a->Pose.Yaw, 30.0);
  EXPECT_DOUBLE_EQ(a->Pose.Pitch, -15.0);
  EXPECT_DOUBLE_EQ(a->Pose.Roll, -4.0);
  auto b = d->poll(2.0);
  ASSERT_TRUE(b);
  EXPECT_DOUBLE_EQ(b->Pose.Yaw, -90.0);
  EXPECT_GE(b->Time, a->Time);
  EXPECT_FALSE(d->poll(0.05));
}

TEST(Trackers, OpenTrackOpenErrorsAreClear)
{
  auto message = [](const std::string& spec)
  {
    try
    {
      TrackerDriverRegistry::instance().open(spec);
    }
    catch (const Error& e)
    {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(
    message("opentrack:99999").find("port must be a number in 0..65535"), std::string::npos);
  EXPECT_NE(
    message("opentrack:no.such.host:4242").find("is not an IPv4 address"), std::string::npos);
  EXPECT_NE(message("opentrack:0?origin=1,2").find("origin must be x,y,z"), std::string::npos);
  EXPECT_NE(message("opentrack:0?invert=w").find("unknown axis 'w'"), std::string::npos);
  EXPECT_NE(message("opentrack:0?colour=red").find("unknown option 'colour'"), std::string::npos);
  auto first = TrackerDriverRegistry::instance().open("opentrack:127.0.0.1:0");
  const int port = dynamic_cast<TrackerDriverOpenTrack*>(first.get())->port();
  EXPECT_NE(message("opentrack:127.0.0.1:" + std::to_string(port)).find("Address already in use"),
    std::string::npos);
}

TEST(Trackers, ExamplePluginDriver)
{
  loadExamplePlugin();
  auto d =
    TrackerDriverRegistry::instance().open("example_circle:?radius=0.5&period=4&rate=1&count=2");
  auto a = d->poll(0), b = d->poll(0);
  ASSERT_TRUE(a && b);
  EXPECT_FALSE(d->poll(0));
  EXPECT_DOUBLE_EQ(a->Pose.Position[2], 1.1);   // t = 0: on +z
  EXPECT_NEAR(b->Pose.Position[0], 0.5, 1e-12); // t = 1 s of a 4 s turn: on +x
  EXPECT_NEAR(b->Pose.Yaw, 90.0, 1e-9);
}

#ifdef PARALLAX_HAVE_ACOUSTICS
// ---------------------------------------------------------------------------------------------
// Sound sources

namespace
{
double rms(const std::vector<float>& s)
{
  double sum = 0;
  for (float v : s)
  {
    sum += double(v) * v;
  }
  return std::sqrt(sum / static_cast<double>(s.size()));
}
} // namespace

TEST(SoundSources, SineHasTheLevelAndAWholeNumberOfPeriods)
{
  std::mt19937 rng(1);
  const auto s = SoundSourceRegistry::instance().generate(
    "sine", { { "frequency", 441.5 }, { "level_db", -12 } }, 48000, rng);
  // round(441.5) = 442 periods in 442 / 441.5 s.
  EXPECT_EQ(s.size(), static_cast<std::size_t>(std::lround(442 / 441.5 * 48000)));
  EXPECT_NEAR(rms(s), std::pow(10.0, -12 / 20.0), 1e-4);
  const auto n =
    SoundSourceRegistry::instance().generate("noise", { { "level_db", -20 } }, 48000, rng);
  EXPECT_EQ(n.size(), 48000u);
  EXPECT_NEAR(rms(n), 0.1, 0.002); // 48000 Gaussian samples: 0.3 % standard error
}

TEST(SoundSources, ValidationNamesTheProblem)
{
  const auto& r = SoundSourceRegistry::instance();
  std::map<std::string, double> p{ { "frequency", 30000 } };
  EXPECT_NE(
    r.complete("sine", p).find("frequency must lie in [1, 20000] (is 30000)"), std::string::npos);
  p = { { "pitch", 1 } };
  EXPECT_NE(
    r.complete("sine", p).find("'sine' has no parameter 'pitch' (known: frequency, level_db)"),
    std::string::npos);
  p = {};
  EXPECT_NE(r.complete("pink", p).find("unknown signal type 'pink' (known: sine, noise"),
    std::string::npos);
  p = {};
  EXPECT_EQ(r.complete("sine", p), "");
  EXPECT_DOUBLE_EQ(p["frequency"], 440);
  EXPECT_DOUBLE_EQ(p["level_db"], -20);
}

TEST(SoundSources, SceneSignalsGoThroughTheRegistry)
{
  const std::string bad = R"({"sources": [{"name": "a", "signal": {"type": "pink"}}]})";
  try
  {
    SoundScene::parse(bad, "room.parallax.json", "/tmp");
    FAIL();
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("room.parallax.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(".sources[0].signal.type"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("unknown signal type 'pink'"), std::string::npos);
  }
  loadExamplePlugin();
  const SoundScene s = SoundScene::parse(
    R"({"sources": [{"name": "c", "signal": {"type": "example_chirp", "start": 300, "end": 600,
        "length": 0.5}}]})",
    "room.parallax.json",
    "/tmp");
  ASSERT_EQ(s.Sources.size(), 1u);
  EXPECT_EQ(s.Sources[0].Signal, "example_chirp");
  EXPECT_DOUBLE_EQ(s.Sources[0].SignalParameters.at("end"), 600);
  EXPECT_DOUBLE_EQ(s.Sources[0].SignalParameters.at("level_db"), -20); // the default
  std::mt19937 rng(1);
  const auto chirp = SoundSourceRegistry::instance().generate(
    "example_chirp", s.Sources[0].SignalParameters, 48000, rng);
  EXPECT_EQ(chirp.size(), 24000u);
  EXPECT_NEAR(rms(chirp), 0.1, 0.002);
  // Zero crossings: the mean frequency (450 Hz) over 0.5 s gives 2 * 225 crossings.
  int crossings = 0;
  for (std::size_t i = 1; i < chirp.size(); ++i)
  {
    crossings += (chirp[i - 1] < 0) != (chirp[i] < 0);
  }
  EXPECT_NEAR(crossings, 450, 2);
}
#endif
