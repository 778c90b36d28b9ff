// SPDX-License-Identifier: GPL-3.0-or-later
// The C3D reader against the values in ../shared/data/mocap/PROVENANCE.md (py-c3d 0.6.0 and
// ezc3d 1.7.2) and the files copied to tests/data/Mocap.
#include "pxC3DFile.h"
#include "pxError.h"
#include "pxMarkerTrial.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <ostream>
#include <string>

namespace
{
using parallax::C3DFile;

std::string shared(const std::string& name)
{
  return std::string(PARALLAX_SHARED_DATA_DIR) + "/mocap/" + name;
}

std::string local(const std::string& name)
{
  return std::string(PARALLAX_TEST_DATA_DIR) + "/Mocap/" + name;
}

bool exists(const std::string& path)
{
  return std::ifstream(path).good();
}

#define REQUIRE_FILE(path)                                                                         \
  if (!exists(path))                                                                               \
  {                                                                                                \
    GTEST_SKIP() << "shared data file absent: " << (path);                                         \
  }

std::size_t invalidCount(const C3DFile& f)
{
  std::size_t n = 0;
  for (std::size_t i = 0; i < f.Points.Frames; ++i)
  {
    for (std::size_t m = 0; m < f.Points.markerCount(); ++m)
    {
      n += f.Points.valid(i, m) ? 0 : 1;
    }
  }
  return n;
}

bool hasWarning(const C3DFile& f, const std::string& quirk)
{
  return std::any_of(f.Warnings.begin(),
    f.Warnings.end(),
    [&](const std::string& w) { return w.rfind(quirk + ":", 0) == 0; });
}

std::vector<std::string> groupNames(const C3DFile& f)
{
  std::vector<std::string> names;
  for (const auto& g : f.Groups)
  {
    names.push_back(g.Name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

/** The PROVENANCE facts of the c3d.org sample01 trial (identical in every encoding). */
void expectEb015(const C3DFile& f)
{
  EXPECT_EQ(f.Points.markerCount(), 26u);
  EXPECT_EQ(f.Points.Frames, 450u);
  EXPECT_EQ(f.Points.FirstFrame, 1);
  EXPECT_EQ(f.lastFrame(), 450);
  EXPECT_DOUBLE_EQ(f.Points.Rate, 50.0);
  EXPECT_EQ(f.analogChannelCount(), 16u);
  EXPECT_EQ(f.AnalogSamplesPerFrame, 4u);
  EXPECT_DOUBLE_EQ(f.AnalogRate, 200.0);
  EXPECT_EQ(f.analogSampleCount(), 1800u);
  EXPECT_EQ(invalidCount(f), 226u);
  const float* p = f.Points.position(0, 0);
  EXPECT_NEAR(p[0], 248.5833, 1e-3);
  EXPECT_NEAR(p[1], 226.8333, 1e-3);
  EXPECT_NEAR(p[2], 37.4167, 1e-3);
  EXPECT_NEAR(f.Points.Residuals[0], 1.3333, 1e-3);
  EXPECT_EQ(f.CameraMasks[0], 62);
  ASSERT_GE(f.Points.Labels.size(), 3u);
  EXPECT_EQ(f.Points.Labels[0], "RFT1");
  EXPECT_EQ(f.Points.Labels[1], "RFT2");
  EXPECT_EQ(f.Points.Labels[2], "RFT3");
  EXPECT_EQ(groupNames(f),
    (std::vector<std::string>{ "ANALOG", "FORCE_PLATFORM", "FPLOC", "POINT", "SUBJECT" }));
  const auto* fp = f.parameter("FORCE_PLATFORM", "USED");
  ASSERT_NE(fp, nullptr);
  EXPECT_EQ(fp->value(), 2.0);
  EXPECT_EQ(
    std::count_if(
      f.Events.begin(), f.Events.end(), [](const parallax::C3DEvent& e) { return e.FromHeader; }),
    3);
}

TEST(C3DReader, Eb015AllFourEncodingsAndTheMovedSectionsAgree)
{
  const std::vector<std::string> names = {
    "Eb015pi.c3d", "Eb015pr.c3d", "Eb015si.c3d", "Eb015vi.c3d", "TESTBPI.c3d"
  };
  const std::vector<std::string> processors = { "intel", "intel", "mips", "dec", "intel" };
  std::vector<C3DFile> files;
  std::vector<std::string> used;
  for (std::size_t i = 0; i < names.size(); ++i)
  {
    std::string path = local(names[i]);
    if (!exists(path))
    {
      path = shared("BTKData/" + names[i]);
    }
    if (!exists(path))
    {
      ASSERT_TRUE(names[i] == "Eb015pr.c3d" || names[i] == "TESTBPI.c3d")
        << "the copied test file is missing: " << local(names[i]);
      continue; // only in the shared collection, which is absent
    }
    SCOPED_TRACE(names[i]);
    files.push_back(parallax::readC3D(path));
    expectEb015(files.back());
    EXPECT_EQ(files.back().Processor, processors[i]);
    used.push_back(names[i]);
    EXPECT_EQ(files.back().FloatStorage, names[i] == "Eb015pr.c3d");
  }
  // Identical values across encodings: the int16 files bit for bit, the float file within
  // the int16 quantisation (the scale, 1/12 mm).
  const C3DFile& ref = files[0];
  ASSERT_GE(files.size(), 3u);
  for (std::size_t i = 1; i < files.size(); ++i)
  {
    SCOPED_TRACE(used[i]);
    const C3DFile& f = files[i];
    ASSERT_EQ(f.Points.Positions.size(), ref.Points.Positions.size());
    ASSERT_EQ(f.Analog.size(), ref.Analog.size());
    const double tolerance = f.FloatStorage ? 1e-3 : 0.0;
    std::size_t differences = 0;
    for (std::size_t k = 0; k < ref.Points.Positions.size(); ++k)
    {
      const float a = ref.Points.Positions[k];
      const float b = f.Points.Positions[k];
      if (std::isnan(a) != std::isnan(b) || (!std::isnan(a) && std::abs(a - b) > tolerance))
      {
        ++differences;
      }
    }
    EXPECT_EQ(differences, 0u);
    double analogDifference = 0.0;
    for (std::size_t k = 0; k < ref.Analog.size(); ++k)
    {
      analogDifference =
        std::max(analogDifference, static_cast<double>(std::abs(ref.Analog[k] - f.Analog[k])));
    }
    EXPECT_LE(analogDifference, 1e-4);
    EXPECT_EQ(f.Points.Labels, ref.Points.Labels);
    ASSERT_EQ(f.Events.size(), ref.Events.size());
    for (std::size_t e = 0; e < f.Events.size(); ++e)
    {
      EXPECT_EQ(f.Events[e].Label, ref.Events[e].Label);
      EXPECT_NEAR(f.Events[e].Time, ref.Events[e].Time, 1e-5);
    }
  }
}

TEST(C3DReader, DecFloatsDecodeToTheIntelValues)
{
  // The DEC file's POINT:SCALE and ANALOG:SCALE are VAX floats; they must equal the Intel ones.
  const std::string dec = shared("BTKData/Eb015vi.c3d");
  const std::string intel = shared("BTKData/Eb015pi.c3d");
  REQUIRE_FILE(dec);
  REQUIRE_FILE(intel);
  const C3DFile d = parallax::readC3D(dec);
  const C3DFile i = parallax::readC3D(intel);
  EXPECT_EQ(d.Processor, "dec");
  EXPECT_FLOAT_EQ(static_cast<float>(d.PointScale), static_cast<float>(i.PointScale));
  EXPECT_NEAR(d.PointScale, 1.0 / 12.0, 1e-6);
  EXPECT_EQ(d.AnalogScales, i.AnalogScales);
  EXPECT_FLOAT_EQ(static_cast<float>(d.parameter("POINT", "RATE")->value()), 50.0f);
}

struct Expected
{
  const char* Path;
  std::size_t Points;
  std::size_t Frames;
  double Rate;
  std::size_t Channels;
  std::size_t PerFrame;
  std::size_t Invalid;
  const char* FirstLabel;
  bool FirstValid;
  float X, Y, Z;
};

/** gtest prints the parameter in test lists: the file, not the bytes. */
void PrintTo(const Expected& e, std::ostream* os)
{
  *os << e.Path;
}

class C3DProvenance : public ::testing::TestWithParam<Expected>
{
};

TEST_P(C3DProvenance, MatchesPyC3dAndEzc3d)
{
  const Expected& e = GetParam();
  const std::string path = shared(e.Path);
  REQUIRE_FILE(path);
  const C3DFile f = parallax::readC3D(path);
  EXPECT_EQ(f.Points.markerCount(), e.Points);
  EXPECT_EQ(f.Points.Frames, e.Frames);
  EXPECT_EQ(f.Points.FirstFrame, 1);
  EXPECT_DOUBLE_EQ(f.Points.Rate, e.Rate);
  EXPECT_EQ(f.analogChannelCount(), e.Channels);
  if (e.Channels > 0)
  {
    EXPECT_EQ(f.AnalogSamplesPerFrame, e.PerFrame);
    EXPECT_EQ(f.analogSampleCount(), e.Frames * e.PerFrame);
  }
  EXPECT_EQ(invalidCount(f), e.Invalid);
  if (e.Points > 0)
  {
    EXPECT_EQ(f.Points.Labels[0], e.FirstLabel);
    EXPECT_EQ(f.Points.valid(0, 0), e.FirstValid);
    if (e.FirstValid)
    {
      const float* p = f.Points.position(0, 0);
      EXPECT_NEAR(p[0], e.X, 1e-3);
      EXPECT_NEAR(p[1], e.Y, 1e-3);
      EXPECT_NEAR(p[2], e.Z, 1e-3);
    }
    else
    {
      EXPECT_TRUE(std::isnan(f.Points.position(0, 0)[0])); // never zeros
      EXPECT_LT(f.Points.Residuals[0], 0.0f);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(SharedFiles,
  C3DProvenance,
  ::testing::Values(
    Expected{ "BTKData/TYPE-4.C3D", 13, 199, 60.0, 6, 20, 653, "H", false, 0, 0, 0 },
    Expected{ "BTKData/standing.C3D", 38, 200, 100.0, 6, 1, 1232, "r should", false, 0, 0, 0 },
    Expected{ "BTKData/dynamic.C3D", 34, 296, 100.0, 6, 1, 3572, "r should", false, 0, 0, 0 },
    Expected{ "BTKData/MyCube.c3d",
      14,
      1,
      50.0,
      0,
      1,
      0,
      "PBLeiden01_1",
      true,
      56.4155f,
      23.8469f,
      358.4448f },
    Expected{ "BTKData/Gait.c3d", 33, 487, 100.0, 28, 10, 9682, "RSHO", false, 0, 0, 0 },
    Expected{ "ezc3d-testFiles/Vicon.c3d",
      51,
      580,
      100.0,
      38,
      20,
      305,
      "boite:gauche_ext",
      true,
      44.1628f,
      -276.8619f,
      675.6968f },
    Expected{ "ezc3d-testFiles/BTS.c3d", 22, 675, 100.0, 44, 10, 7661, "c7", false, 0, 0, 0 },
    Expected{ "ezc3d-testFiles/C3DRotationExample.c3d",
      0,
      340,
      85.0,
      0,
      1,
      0,
      "",
      false,
      0,
      0,
      0 }),
  [](const ::testing::TestParamInfo<Expected>& param)
  {
    // "BTKData/TYPE-4.C3D" -> "TYPE_4_C3D"
    std::string name = param.param.Path;
    name = name.substr(name.find('/') + 1);
    for (char& c : name)
    {
      if (!std::isalnum(static_cast<unsigned char>(c)))
      {
        c = '_';
      }
    }
    return name;
  });

TEST(C3DReader, GroupsOfViconAreAllKept)
{
  const std::string path = shared("ezc3d-testFiles/Vicon.c3d");
  REQUIRE_FILE(path);
  const C3DFile f = parallax::readC3D(path);
  EXPECT_EQ(groupNames(f),
    (std::vector<std::string>{ "ANALOG",
      "ANALYSIS",
      "EVENT",
      "EVENT_CONTEXT",
      "FORCE_PLATFORM",
      "MANUFACTURER",
      "POINT",
      "SUBJECTS",
      "TRIAL" }));
  EXPECT_EQ(f.parameter("EVENT", "USED")->value(), 0.0);
  EXPECT_DOUBLE_EQ(f.AnalogRate, 2000.0);
}

TEST(C3DReader, AnalogUsesPerChannelScaleOffsetAndGeneralScale)
{
  // Independent check of one analog sample: decode the raw int16 word by hand from the bytes.
  const std::string path = shared("BTKData/Eb015pi.c3d");
  REQUIRE_FILE(path);
  const C3DFile f = parallax::readC3D(path);
  std::ifstream in(path, std::ios::binary);
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), {});
  const std::size_t dataStart = (bytes[16] | (bytes[17] << 8));
  const std::size_t frameBytes = (4 * 26 + 64) * 2;
  for (std::size_t frame : { std::size_t(0), std::size_t(100), std::size_t(449) })
  {
    for (std::size_t c : { std::size_t(0), std::size_t(5), std::size_t(15) })
    {
      const std::size_t at = (dataStart - 1) * 512 + frame * frameBytes + 4 * 26 * 2 + 2 * c;
      const auto raw = static_cast<std::int16_t>(bytes[at] | (bytes[at + 1] << 8));
      const double expected = (raw - f.AnalogOffsets[c]) * f.AnalogScales[c] * f.AnalogGeneralScale;
      EXPECT_NEAR(f.Analog[frame * 4 * 16 + c], expected, 1e-5 * std::max(1.0, std::abs(expected)));
    }
  }
}

TEST(C3DReader, QuirksAreHandledWithNamedWarnings)
{
  {
    const std::string path = shared("BTKData/standing.C3D");
    REQUIRE_FILE(path);
    const C3DFile f = parallax::readC3D(path);
    EXPECT_TRUE(hasWarning(f, "missing-parameter"));
    EXPECT_TRUE(hasWarning(f, "duplicate-label"));
  }
  {
    const std::string path = shared("BTKData/MACsample.c3d");
    REQUIRE_FILE(path);
    const C3DFile f = parallax::readC3D(path);
    EXPECT_EQ(f.Processor, "mips");
    EXPECT_FALSE(f.FloatStorage);
    EXPECT_EQ(f.Points.markerCount(), 33u);
    EXPECT_EQ(f.Points.Frames, 180u);
    EXPECT_DOUBLE_EQ(f.Points.Rate, 60.0);
    EXPECT_TRUE(hasWarning(f, "scale-mismatch"));
    EXPECT_NEAR(f.PointScale, 0.021541154, 1e-7); // POINT:SCALE, not the header's 0.0551
  }
  {
    const std::string path = shared("BTKData/mocap36.c3d");
    REQUIRE_FILE(path);
    const C3DFile f = parallax::readC3D(path);
    EXPECT_TRUE(hasWarning(f, "missing-description-length"));
    EXPECT_EQ(f.Points.markerCount(), 36u);
    EXPECT_EQ(f.Points.Frames, 1380u);
    EXPECT_DOUBLE_EQ(f.Points.Rate, 100.0);
    EXPECT_EQ(f.analogChannelCount(), 0u);
    std::size_t finite = 0;
    for (float v : f.Points.Positions)
    {
      finite += std::isfinite(v) ? 1 : 0;
    }
    EXPECT_GT(finite, f.Points.Positions.size() / 2);
  }
  {
    const std::string path = shared("ezc3d-testFiles/C3DRotationExample.c3d");
    REQUIRE_FILE(path);
    const C3DFile f = parallax::readC3D(path);
    EXPECT_TRUE(hasWarning(f, "rotation-group"));
    EXPECT_NE(f.group("ROTATION"), nullptr);
  }
}

// The ROTATION group's samples, against ezc3d 1.7.2 (`c3d["data"]["rotations"]`, 4 x 4 x 21 x
// 340): 21 matrices per frame at 85 Hz, 78 invalid samples (0 for the world body, 5 for each
// leg segment, 3 for the others), pelvis at frame index 100 and its first valid sample.
TEST(C3DReader, RotationGroupSamplesMatchEzc3d)
{
  const std::string path = shared("ezc3d-testFiles/C3DRotationExample.c3d");
  REQUIRE_FILE(path);
  const C3DFile f = parallax::readC3D(path);
  const parallax::C3DRotations& r = f.Rotations;
  ASSERT_EQ(r.count(), 21u);
  EXPECT_EQ(r.Labels[0], "worldbody_4X4");
  EXPECT_EQ(r.Labels[1], "pelvis_4X4");
  EXPECT_EQ(r.Labels[20], "head_4X4");
  EXPECT_EQ(r.Ratio, 1u);
  EXPECT_DOUBLE_EQ(r.Rate, 85.0);
  ASSERT_EQ(r.Samples, 340u);
  std::size_t invalid = 0;
  std::vector<std::size_t> perRotation(21, 0);
  for (std::size_t s = 0; s < r.Samples; ++s)
  {
    for (std::size_t k = 0; k < r.count(); ++k)
    {
      if (!r.valid(s, k))
      {
        ++invalid;
        ++perRotation[k];
        EXPECT_TRUE(std::isnan(r.matrix(s, k)[0]));
      }
    }
  }
  EXPECT_EQ(invalid, 78u);
  EXPECT_EQ(perRotation[0], 0u);
  EXPECT_EQ(perRotation[1], 5u);
  EXPECT_EQ(perRotation[20], 3u);
  EXPECT_FALSE(r.valid(0, 1));
  EXPECT_TRUE(r.valid(1, 1));
  const double pelvis100[16] = { 0.9988728,
    0.047416,
    -0.0022221,
    -273.2303162,
    -0.0474468,
    0.9987313,
    -0.0168705,
    693.9060059,
    0.0014194,
    0.016957,
    0.9998552,
    922.7565918,
    0,
    0,
    0,
    1 };
  const double pelvis1[16] = { 0.9981952,
    0.0551594,
    0.0237431,
    -281.2736511,
    -0.0541529,
    0.9976853,
    -0.0411291,
    689.0760498,
    -0.0259568,
    0.0397691,
    0.9988717,
    941.3675537,
    0,
    0,
    0,
    1 };
  for (int i = 0; i < 16; ++i)
  {
    EXPECT_NEAR(r.matrix(100, 1)[i], pelvis100[i], 1e-4) << i;
    EXPECT_NEAR(r.matrix(1, 1)[i], pelvis1[i], 1e-4) << i;
  }
  // The world body is the identity in every frame; the rotation parts are orthonormal.
  for (std::size_t s = 0; s < r.Samples; s += 17)
  {
    for (int i = 0; i < 16; ++i)
    {
      EXPECT_FLOAT_EQ(r.matrix(s, 0)[i], (i % 5 == 0) ? 1.0f : 0.0f);
    }
    if (r.valid(s, 1))
    {
      const float* m = r.matrix(s, 1);
      for (int a = 0; a < 3; ++a)
      {
        double dot = 0.0;
        for (int k = 0; k < 3; ++k)
        {
          dot += static_cast<double>(m[4 * k + a]) * m[4 * k + a];
        }
        EXPECT_NEAR(dot, 1.0, 1e-5);
      }
    }
  }
  // info reads parameters only: the layout without the samples.
  parallax::C3DReadOptions options;
  options.ParametersOnly = true;
  const C3DFile head = parallax::readC3D(path, options);
  EXPECT_EQ(head.Rotations.count(), 21u);
  EXPECT_EQ(head.Rotations.Samples, 340u);
  EXPECT_TRUE(head.Rotations.Matrices.empty());
}

TEST(C3DReader, BadFilesGiveErrorsNamingTheFile)
{
  for (const char* name : { "BTKData/Empty.c3d", "BTKData/badParameterOffset.c3d" })
  {
    const std::string path = shared(name);
    REQUIRE_FILE(path);
    try
    {
      parallax::readC3D(path);
      ADD_FAILURE() << name << " was accepted";
    }
    catch (const parallax::Error& e)
    {
      EXPECT_EQ(e.subject(), path);
      EXPECT_FALSE(e.reason().empty());
    }
  }
  EXPECT_THROW(parallax::readC3D("/no/such/file.c3d"), parallax::Error);
}

TEST(C3DReader, ReadMarkerTrialDispatchesOnTheExtension)
{
  const std::string path = shared("BTKData/Eb015pi.c3d");
  REQUIRE_FILE(path);
  std::vector<std::string> warnings;
  const parallax::MarkerTrial t = parallax::readMarkerTrial(path, &warnings);
  EXPECT_EQ(t.markerCount(), 26u);
  EXPECT_EQ(t.Frames, 450u);
  EXPECT_EQ(t.Units, "mm");
  EXPECT_THROW(parallax::readMarkerTrial("x.xyz"), parallax::Error);
}
} // namespace
