// SPDX-License-Identifier: GPL-3.0-or-later
// The C3D writer: read-write round trips keep every value and parameter; files tampered with
// the known real-world quirks are read by trusting what the data proves.
#include "pxC3DFile.h"
#include "pxError.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

namespace
{
using parallax::C3DFile;

std::string local(const std::string& name)
{
  return std::string(PARALLAX_TEST_DATA_DIR) + "/Mocap/" + name;
}

std::string temp(const std::string& name)
{
  std::filesystem::create_directories(PARALLAX_TEST_OUTPUT_DIR);
  return std::string(PARALLAX_TEST_OUTPUT_DIR) + "/mocap-" + name;
}

bool hasWarning(const C3DFile& f, const std::string& quirk)
{
  return std::any_of(f.Warnings.begin(),
    f.Warnings.end(),
    [&](const std::string& w) { return w.rfind(quirk + ":", 0) == 0; });
}

std::vector<unsigned char> load(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::vector<unsigned char>((std::istreambuf_iterator<char>(in)), {});
}

void save(const std::string& path, const std::vector<unsigned char>& bytes)
{
  std::ofstream out(path, std::ios::binary);
  out.write(
    reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

void expectSameSamples(const C3DFile& a, const C3DFile& b)
{
  ASSERT_EQ(a.Points.Frames, b.Points.Frames);
  ASSERT_EQ(a.Points.markerCount(), b.Points.markerCount());
  EXPECT_EQ(a.Points.Labels, b.Points.Labels);
  EXPECT_EQ(a.Points.FirstFrame, b.Points.FirstFrame);
  EXPECT_DOUBLE_EQ(a.Points.Rate, b.Points.Rate);
  for (std::size_t k = 0; k < a.Points.Positions.size(); ++k)
  {
    const float x = a.Points.Positions[k];
    const float y = b.Points.Positions[k];
    ASSERT_EQ(std::isnan(x), std::isnan(y)) << "sample " << k;
    if (!std::isnan(x))
    {
      ASSERT_EQ(x, y) << "sample " << k; // float storage keeps the decoded floats exactly
    }
  }
  for (std::size_t k = 0; k < a.Points.Residuals.size(); ++k)
  {
    ASSERT_NEAR(a.Points.Residuals[k], b.Points.Residuals[k], 1e-5) << "residual " << k;
  }
  EXPECT_EQ(a.CameraMasks, b.CameraMasks);
  ASSERT_EQ(a.Analog.size(), b.Analog.size());
  EXPECT_EQ(a.AnalogLabels, b.AnalogLabels);
  for (std::size_t k = 0; k < a.Analog.size(); ++k)
  {
    ASSERT_NEAR(a.Analog[k], b.Analog[k], 1e-6 * std::max(1.0f, std::abs(a.Analog[k])))
      << "analog " << k;
  }
}

TEST(C3DWriter, RoundTripKeepsValuesAndParameters)
{
  for (const char* name : { "Eb015pi.c3d", "Eb015si.c3d", "Eb015vi.c3d", "MyCube.c3d" })
  {
    SCOPED_TRACE(name);
    const C3DFile original = parallax::readC3D(local(name));
    const std::string out = temp(std::string("roundtrip-") + name);
    parallax::writeC3D(out, original);
    const C3DFile copy = parallax::readC3D(out);
    EXPECT_EQ(copy.Processor, "intel");
    EXPECT_TRUE(copy.FloatStorage);
    EXPECT_TRUE(copy.Warnings.empty()) << copy.Warnings.front();
    expectSameSamples(original, copy);
    EXPECT_EQ(copy.AnalogScales, original.AnalogScales);
    EXPECT_EQ(copy.AnalogOffsets, original.AnalogOffsets);
    EXPECT_FLOAT_EQ(
      static_cast<float>(copy.AnalogGeneralScale), static_cast<float>(original.AnalogGeneralScale));
    ASSERT_EQ(copy.Events.size(), original.Events.size());
    for (std::size_t e = 0; e < copy.Events.size(); ++e)
    {
      EXPECT_EQ(copy.Events[e].Label, original.Events[e].Label);
      EXPECT_NEAR(copy.Events[e].Time, original.Events[e].Time, 1e-5);
      EXPECT_EQ(copy.Events[e].FromHeader, original.Events[e].FromHeader);
    }
    // Every parameter of the original is in the copy with the same content, except the ones
    // the writer must bring in line with the new layout.
    const std::vector<std::string> rewritten = {
      "POINT:SCALE", "POINT:DATA_START", "ANALOG:FORMAT"
    };
    for (const auto& g : original.Groups)
    {
      for (const auto& p : g.Parameters)
      {
        const std::string full = g.Name + ":" + p.Name;
        if (std::find(rewritten.begin(), rewritten.end(), full) != rewritten.end())
        {
          continue;
        }
        const parallax::C3DParameter* q = copy.parameter(g.Name, p.Name);
        ASSERT_NE(q, nullptr) << full;
        EXPECT_EQ(q->Type, p.Type) << full;
        EXPECT_EQ(q->Strings, p.Strings) << full;
        ASSERT_EQ(q->Values.size(), p.Values.size()) << full;
        for (std::size_t i = 0; i < p.Values.size(); ++i)
        {
          EXPECT_FLOAT_EQ(static_cast<float>(q->Values[i]), static_cast<float>(p.Values[i]))
            << full << "[" << i << "]";
        }
      }
    }
    EXPECT_NEAR(copy.parameter("POINT", "SCALE")->value(), -original.PointScale, 1e-7);
  }
}

C3DFile synthetic(std::size_t frames, std::size_t markers, long long first);

// Every processor type (Intel, DEC/VAX, MIPS) and both storages: the parameter section names
// the processor, the reader decodes the same values. int16 from an int16 trial with the same
// scale gives back the very same counts, so the values are exact; float storage keeps the floats.
TEST(C3DWriter, EveryProcessorAndStorageRoundTrips)
{
  const C3DFile original = parallax::readC3D(local("Eb015pi.c3d"));
  ASSERT_FALSE(original.FloatStorage);
  for (const char* processor : { "intel", "dec", "mips" })
  {
    for (bool floats : { true, false })
    {
      SCOPED_TRACE(std::string(processor) + (floats ? " float" : " int16"));
      parallax::C3DWriteOptions options;
      options.Processor = processor;
      options.FloatStorage = floats;
      const std::string out =
        temp(std::string("eb015-") + processor + (floats ? "-float" : "-int16") + ".c3d");
      parallax::writeC3D(out, original, options);
      const std::vector<unsigned char> bytes = load(out);
      ASSERT_GT(bytes.size(), 1024u);
      EXPECT_EQ(bytes[512 + 3],
        std::string(processor) == "intel" ? 84 : (std::string(processor) == "dec" ? 85 : 86));
      const C3DFile copy = parallax::readC3D(out);
      EXPECT_EQ(copy.Processor, processor);
      EXPECT_EQ(copy.FloatStorage, floats);
      EXPECT_TRUE(copy.Warnings.empty()) << copy.Warnings.front();
      EXPECT_NEAR(copy.PointScale, original.PointScale, 1e-7);
      expectSameSamples(original, copy);
      ASSERT_EQ(copy.Events.size(), original.Events.size());
      EXPECT_EQ(
        copy.parameter("FPLOC", "OBJ") != nullptr, original.parameter("FPLOC", "OBJ") != nullptr);
    }
  }
  // The shared DEC and MIPS encodings of the same trial decode like our DEC and MIPS files.
  const C3DFile dec = parallax::readC3D(local("Eb015vi.c3d"));
  const C3DFile ours = parallax::readC3D(temp("eb015-dec-int16.c3d"));
  expectSameSamples(dec, ours);
}

TEST(C3DWriter, Int16ScaleIsChosenSoEveryCoordinateFits)
{
  C3DFile file = synthetic(300, 5, 1);
  file.PointScale = 0.001; // 1000 mm would need 1e6 counts: too fine for int16
  parallax::C3DWriteOptions options;
  options.FloatStorage = false;
  options.Processor = "mips";
  const std::string out = temp("int16-auto.c3d");
  parallax::writeC3D(out, file, options);
  const C3DFile copy = parallax::readC3D(out);
  EXPECT_FALSE(copy.FloatStorage);
  double largest = 0.0;
  for (float v : file.Points.Positions)
  {
    largest = std::isfinite(v) ? std::max(largest, std::abs(static_cast<double>(v))) : largest;
  }
  EXPECT_NEAR(copy.PointScale, largest / 32767.0, 1e-9);
  ASSERT_EQ(copy.Points.Positions.size(), file.Points.Positions.size());
  for (std::size_t k = 0; k < file.Points.Positions.size(); ++k)
  {
    const float a = file.Points.Positions[k];
    const float b = copy.Points.Positions[k];
    ASSERT_EQ(std::isnan(a), std::isnan(b)) << k;
    if (!std::isnan(a))
    {
      ASSERT_NEAR(a, b, copy.PointScale * 0.5 + 1e-4) << k; // half a count
    }
  }
  // Camera masks keep their 7 bits (the synthetic ones are < 128).
  EXPECT_EQ(copy.CameraMasks, file.CameraMasks);
  // An explicit scale that is too fine is an error naming the file, the old file survives.
  options.Scale = 0.01;
  try
  {
    parallax::writeC3D(out, file, options);
    FAIL() << "no error";
  }
  catch (const parallax::Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("int16-auto.c3d"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("does not fit 16 bits"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(parallax::readC3D(out));
  options.Processor = "vax";
  EXPECT_THROW(parallax::writeC3D(out, file, options), parallax::Error);
}

TEST(C3DWriter, RotationsRoundTripInEveryProcessorFormat)
{
  const std::string path =
    std::string(PARALLAX_SHARED_DATA_DIR) + "/mocap/ezc3d-testFiles/C3DRotationExample.c3d";
  if (!std::filesystem::exists(path))
  {
    GTEST_SKIP() << "shared file absent: " << path;
  }
  const C3DFile original = parallax::readC3D(path);
  ASSERT_EQ(original.Rotations.count(), 21u);
  for (const char* processor : { "intel", "dec", "mips" })
  {
    SCOPED_TRACE(processor);
    parallax::C3DWriteOptions options;
    options.Processor = processor;
    const std::string out = temp(std::string("rotations-") + processor + ".c3d");
    parallax::writeC3D(out, original, options);
    const C3DFile copy = parallax::readC3D(out);
    const parallax::C3DRotations& a = original.Rotations;
    const parallax::C3DRotations& b = copy.Rotations;
    ASSERT_EQ(b.count(), a.count());
    EXPECT_EQ(b.Labels, a.Labels);
    EXPECT_DOUBLE_EQ(b.Rate, a.Rate);
    ASSERT_EQ(b.Samples, a.Samples);
    ASSERT_EQ(b.Matrices.size(), a.Matrices.size());
    for (std::size_t i = 0; i < a.Reliability.size(); ++i)
    {
      ASSERT_EQ(a.Reliability[i] < 0.0f, b.Reliability[i] < 0.0f) << i;
    }
    for (std::size_t i = 0; i < a.Matrices.size(); ++i)
    {
      ASSERT_EQ(std::isnan(a.Matrices[i]), std::isnan(b.Matrices[i])) << i;
      if (!std::isnan(a.Matrices[i]))
      {
        ASSERT_EQ(a.Matrices[i], b.Matrices[i]) << i;
      }
    }
  }
  // Markers and rotations together: the point data ends where the rotations begin.
  C3DFile both = synthetic(original.Points.Frames, 3, 1);
  both.Points.Rate = original.Points.Rate;
  both.Rotations = original.Rotations;
  both.ensureGroup("ROTATION");
  const std::string out = temp("markers-and-rotations.c3d");
  parallax::writeC3D(out, both);
  const C3DFile copy = parallax::readC3D(out);
  EXPECT_TRUE(copy.Warnings.size() == 1 && hasWarning(copy, "rotation-group"));
  expectSameSamples(both, copy);
  EXPECT_EQ(copy.Rotations.Samples, original.Rotations.Samples);
  EXPECT_EQ(copy.Rotations.matrix(100, 1)[3], original.Rotations.matrix(100, 1)[3]);
}

C3DFile synthetic(std::size_t frames, std::size_t markers, long long first)
{
  parallax::MarkerTrial trial;
  for (std::size_t m = 0; m < markers; ++m)
  {
    trial.Labels.push_back("M" + std::to_string(m));
  }
  trial.Rate = 120.0;
  trial.FirstFrame = first;
  trial.resize(frames, markers);
  trial.Residuals.assign(frames * markers, 0.0f);
  for (std::size_t f = 0; f < frames; ++f)
  {
    for (std::size_t m = 0; m < markers; ++m)
    {
      float* p = trial.position(f, m);
      if ((f + 3 * m) % 7 == 0)
      {
        trial.Residuals[f * markers + m] = -1.0f; // invalid, stays NaN
        continue;
      }
      p[0] = static_cast<float>(
        1000.0 * std::sin(0.01 * static_cast<double>(f) + static_cast<double>(m)));
      p[1] = static_cast<float>(m) * 10.5f;
      p[2] = -static_cast<float>(f) * 0.25f;
      trial.Residuals[f * markers + m] = static_cast<float>((f + m) % 200);
    }
  }
  C3DFile file = parallax::makeC3DFile(trial);
  for (std::size_t i = 0; i < file.CameraMasks.size(); ++i)
  {
    file.CameraMasks[i] = static_cast<std::uint8_t>(i % 128);
  }
  for (std::size_t i = 0; i < file.CameraMasks.size(); ++i)
  {
    if (file.Points.Residuals[i] < 0.0f)
    {
      file.CameraMasks[i] = 0;
    }
  }
  return file;
}

TEST(C3DWriter, SyntheticTrialWithAnalogEventsAndManyLabels)
{
  C3DFile file = synthetic(50, 300, 1); // 300 markers: POINT:LABELS and LABELS2
  file.AnalogLabels = { "Fx", "Fy", "EMG" };
  file.AnalogUnits = { "N", "N", "V" };
  file.AnalogDescriptions = { "", "", "" };
  file.AnalogScales = { 0.5, 2.0, -0.001 };
  file.AnalogOffsets = { 0.0, 10.0, -3.0 };
  file.AnalogGeneralScale = 1.5;
  file.AnalogSamplesPerFrame = 4;
  file.Analog.resize(50 * 4 * 3);
  for (std::size_t i = 0; i < file.Analog.size(); ++i)
  {
    file.Analog[i] = static_cast<float>(std::cos(0.1 * static_cast<double>(i)) * 100.0);
  }
  parallax::C3DEvent strike;
  strike.Label = "Foot Strike";
  strike.Context = "Left";
  strike.Description = "heel contact";
  strike.Time = 65.5; // 1 minute 5.5 seconds in EVENT:TIMES
  file.Events.push_back(strike);
  parallax::C3DEvent header;
  header.Label = "RHS";
  header.Time = 0.25;
  header.FromHeader = true;
  file.Events.push_back(header);
  parallax::C3DGroup custom;
  custom.Name = "SUBJECTS";
  parallax::C3DParameter names;
  names.Name = "NAMES";
  names.Type = -1;
  names.Strings = { "alice", "bob" };
  names.Dimensions = { 5, 2 };
  custom.Parameters.push_back(names);
  file.Groups.push_back(custom);

  const std::string out = temp("synthetic.c3d");
  parallax::writeC3D(out, file);
  const C3DFile copy = parallax::readC3D(out);
  EXPECT_TRUE(copy.Warnings.empty()) << copy.Warnings.front();
  expectSameSamples(file, copy);
  EXPECT_NE(copy.parameter("POINT", "LABELS2"), nullptr);
  EXPECT_EQ(copy.AnalogUnits, file.AnalogUnits);
  EXPECT_DOUBLE_EQ(copy.AnalogRate, 480.0);
  ASSERT_EQ(copy.Events.size(), 2u);
  const auto& h = copy.Events[0].FromHeader ? copy.Events[0] : copy.Events[1];
  const auto& g = copy.Events[0].FromHeader ? copy.Events[1] : copy.Events[0];
  EXPECT_EQ(h.Label, "RHS");
  EXPECT_NEAR(h.Time, 0.25, 1e-6);
  EXPECT_EQ(g.Label, "Foot Strike");
  EXPECT_EQ(g.Context, "Left");
  EXPECT_EQ(g.Description, "heel contact");
  EXPECT_NEAR(g.Time, 65.5, 1e-5);
  EXPECT_EQ(copy.parameter("EVENT", "TIMES")->Values[0], 1.0); // minutes
  EXPECT_EQ(copy.parameter("SUBJECTS", "NAMES")->Strings, names.Strings);
}

TEST(C3DWriter, MoreThan65535FramesUseActualStartAndEndField)
{
  const C3DFile file = synthetic(66000, 1, 70000);
  const std::string out = temp("long.c3d");
  parallax::writeC3D(out, file);
  const C3DFile copy = parallax::readC3D(out);
  EXPECT_EQ(copy.Points.Frames, 66000u);
  EXPECT_EQ(copy.Points.FirstFrame, 70000);
  EXPECT_EQ(copy.lastFrame(), 70000 + 66000 - 1);
  expectSameSamples(file, copy);
  const auto* start = copy.parameter("TRIAL", "ACTUAL_START_FIELD");
  ASSERT_NE(start, nullptr);
  EXPECT_EQ(start->unsignedValue(0) + 65536 * start->unsignedValue(1), 70000);
}

TEST(C3DWriter, QuirkyHeadersAreReadByWhatTheDataProves)
{
  C3DFile file = synthetic(40, 5, 1);
  file.AnalogLabels = { "A", "B" };
  file.AnalogScales = { 1.0, 1.0 };
  file.AnalogOffsets = { 0.0, 0.0 };
  file.AnalogSamplesPerFrame = 2;
  file.Analog.assign(40 * 2 * 2, 0.0f);
  for (std::size_t i = 0; i < file.Analog.size(); ++i)
  {
    file.Analog[i] = static_cast<float>(i);
  }
  const std::string good = temp("quirk-good.c3d");
  parallax::writeC3D(good, file);
  const std::vector<unsigned char> bytes = load(good);

  {
    // Header analog count disagrees with ANALOG:USED x rate ratio (4 words per frame).
    std::vector<unsigned char> b = bytes;
    b[4] = 9;
    b[5] = 0;
    const std::string path = temp("quirk-analog.c3d");
    save(path, b);
    const C3DFile f = parallax::readC3D(path);
    EXPECT_TRUE(hasWarning(f, "analog-count-mismatch"));
    expectSameSamples(file, f);
  }
  {
    // Header scale differs from POINT:SCALE.
    std::vector<unsigned char> b = bytes;
    const float wrong = -0.5f;
    std::memcpy(&b[12], &wrong, 4);
    const std::string path = temp("quirk-scale.c3d");
    save(path, b);
    const C3DFile f = parallax::readC3D(path);
    EXPECT_TRUE(hasWarning(f, "scale-mismatch"));
    EXPECT_DOUBLE_EQ(f.PointScale, 1.0);
    expectSameSamples(file, f);
  }
  {
    // The header (and TRIAL) promise more frames than the data holds: cut the file.
    const std::size_t frameBytes = (4 * 5 + 4) * 4;
    const std::size_t dataStart = (bytes[16] | (bytes[17] << 8));
    std::vector<unsigned char> b(
      bytes.begin(), bytes.begin() + static_cast<long>((dataStart - 1) * 512 + 30 * frameBytes));
    const std::string path = temp("quirk-frames.c3d");
    save(path, b);
    const C3DFile f = parallax::readC3D(path);
    EXPECT_TRUE(hasWarning(f, "header-frame-count"));
    EXPECT_EQ(f.Points.Frames, 30u);
    for (std::size_t k = 0; k < f.Points.Positions.size(); ++k)
    {
      const float x = file.Points.Positions[k];
      const float y = f.Points.Positions[k];
      ASSERT_TRUE((std::isnan(x) && std::isnan(y)) || x == y);
    }
    // No complete frame at all: a clear error.
    b.resize((dataStart - 1) * 512 + 10);
    save(path, b);
    EXPECT_THROW(parallax::readC3D(path), parallax::Error);
  }
  {
    // Not a C3D file / bad processor byte.
    std::vector<unsigned char> b = bytes;
    b[1] = 0x51;
    const std::string path = temp("quirk-magic.c3d");
    save(path, b);
    EXPECT_THROW(parallax::readC3D(path), parallax::Error);
    b = bytes;
    b[512 + 3] = 99;
    save(path, b);
    EXPECT_THROW(parallax::readC3D(path), parallax::Error);
  }
}

TEST(C3DWriter, FailedWriteKeepsTheOldFileAndNamesThePath)
{
  EXPECT_THROW(parallax::writeC3D("/no/such/folder/x.c3d", synthetic(2, 2, 1)), parallax::Error);
  C3DFile bad = synthetic(2, 2, 1);
  bad.Points.Positions.pop_back();
  const std::string path = temp("keep.c3d");
  save(path, { 1, 2, 3 });
  EXPECT_THROW(parallax::writeC3D(path, bad), parallax::Error);
  EXPECT_EQ(load(path), (std::vector<unsigned char>{ 1, 2, 3 }));
}
} // namespace

namespace
{
TEST(C3DReader, CorruptedBytesGiveErrorsOrValuesNeverCrashes)
{
  // Deterministic corruption of the header and parameter section of a real file: every
  // outcome must be a parsed file or a parallax::Error, never a crash, hang or other exception.
  const std::vector<unsigned char> original = load(local("Eb015pi.c3d"));
  const std::string path = temp("corrupt.c3d");
  unsigned state = 12345u;
  auto next = [&state]
  {
    state = state * 1103515245u + 12345u;
    return (state >> 8) & 0xffffffu;
  };
  int parsed = 0;
  int rejected = 0;
  for (int round = 0; round < 300; ++round)
  {
    std::vector<unsigned char> b = original;
    const int flips = 1 + static_cast<int>(next() % 8);
    for (int i = 0; i < flips; ++i)
    {
      const std::size_t at = next() % (10 * 512); // header and parameter blocks
      b[at] = static_cast<unsigned char>(next() & 0xff);
    }
    if (round % 10 == 0)
    {
      b.resize(next() % b.size()); // truncated as well
    }
    save(path, b);
    try
    {
      const C3DFile f = parallax::readC3D(path);
      EXPECT_EQ(f.Points.Positions.size(), f.Points.Frames * f.Points.markerCount() * 3);
      ++parsed;
    }
    catch (const parallax::Error& e)
    {
      EXPECT_EQ(e.subject(), path);
      ++rejected;
    }
  }
  EXPECT_EQ(parsed + rejected, 300);
  EXPECT_GT(rejected, 0);
}
} // namespace
