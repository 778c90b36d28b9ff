// SPDX-License-Identifier: GPL-3.0-or-later
// Loading SOFA files: the MIT KEMAR facts (Gardner & Martin 1994, Debian's libmysofa1) and the
// errors for files that do not load.
#include "pxAcousticsTestUtilities.h"

#include "pxError.h"
#include "pxHrtfSet.h"
#include "vtkPxHrtfDirectionsSource.h"

#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

using parallax::Error;
using parallax::HrtfSet;

namespace
{
std::string readAll(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void writeAll(const std::string& path, const std::string& bytes)
{
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

std::string loadError(const std::string& path)
{
  try
  {
    HrtfSet::load(path);
  }
  catch (const Error& e)
  {
    return e.what();
  }
  return "";
}
}

TEST(HrtfSet, KemarFacts)
{
  PX_REQUIRE_KEMAR(0);
  // PROVENANCE / references.md section 4: 710 directions, 512 taps at 44.1 kHz.
  EXPECT_EQ(kemarSet->size(), 710);
  EXPECT_EQ(kemarSet->taps(), 512);
  EXPECT_DOUBLE_EQ(kemarSet->sampleRate(), 44100.0);
  // Directions from -40 to 90 degrees elevation; 72 azimuths in the horizontal plane.
  int horizontal = 0;
  double minEl = 1e9, maxEl = -1e9;
  for (const auto& d : kemarSet->directions())
  {
    minEl = std::min(minEl, d.Elevation);
    maxEl = std::max(maxEl, d.Elevation);
    horizontal += std::abs(d.Elevation) < 1e-3;
  }
  EXPECT_NEAR(minEl, -40, 1e-3);
  EXPECT_NEAR(maxEl, 90, 1e-3);
  EXPECT_EQ(horizontal, 72);
  // Ear order: a source at 90 degrees (left) is louder in ear 0.
  const int left = kemarSet->nearest(90, 0);
  double e0 = 0, e1 = 0;
  for (int i = 0; i < kemarSet->taps(); ++i)
  {
    e0 += kemarSet->ir(left, 0)[i] * kemarSet->ir(left, 0)[i];
    e1 += kemarSet->ir(left, 1)[i] * kemarSet->ir(left, 1)[i];
  }
  EXPECT_GT(e0, 10 * e1);
}

TEST(HrtfSet, ResamplesToTheOutputRate)
{
  PX_REQUIRE_KEMAR(48000);
  EXPECT_DOUBLE_EQ(kemarSet->sampleRate(), 48000.0);
  EXPECT_DOUBLE_EQ(kemarSet->fileSampleRate(), 44100.0);
  // 512 taps * 48000 / 44100 = 557.3: libmysofa's resampler gives 558 taps.
  EXPECT_NEAR(kemarSet->taps(), 512.0 * 48000 / 44100, 1.0);
  // The energy of a response is kept by resampling (band-limited IRs) to a few per cent.
  const HrtfSet* native = parallax::test::kemar(0);
  ASSERT_NE(native, nullptr);
  const int i = native->nearest(30, 0);
  double e44 = 0, e48 = 0;
  for (int k = 0; k < native->taps(); ++k)
  {
    e44 += native->ir(i, 0)[k] * native->ir(i, 0)[k];
  }
  for (int k = 0; k < kemarSet->taps(); ++k)
  {
    e48 += kemarSet->ir(i, 0)[k] * kemarSet->ir(i, 0)[k];
  }
  // Energy per second of signal: scale by the rate ratio.
  EXPECT_NEAR(e48 / 48000 / (e44 / 44100), 1.0, 0.05);
}

TEST(HrtfSet, NearestDirection)
{
  PX_REQUIRE_KEMAR(0);
  const auto& d = kemarSet->directions()[kemarSet->nearest(92, 1)];
  EXPECT_NEAR(d.Azimuth, 90, 1e-3);
  EXPECT_NEAR(d.Elevation, 0, 1e-3);
  const auto& up = kemarSet->directions()[kemarSet->nearest(17, 89)];
  EXPECT_NEAR(up.Elevation, 90, 1e-3);
}

TEST(HrtfSet, ErrorsNameTheFileAndTheReason)
{
  const std::string missing = parallax::test::outputPath("no-such.sofa");
  EXPECT_NE(loadError(missing).find("no-such.sofa: no such file"), std::string::npos);

  const std::string text = parallax::test::outputPath("text.sofa");
  writeAll(text, "this is not a SOFA file at all\n");
  EXPECT_NE(
    loadError(text).find("text.sofa: not a SOFA file (no HDF5 signature"), std::string::npos);

  const std::string empty = parallax::test::outputPath("empty.sofa");
  writeAll(empty, "");
  EXPECT_NE(loadError(empty).find("not a SOFA file"), std::string::npos);

  EXPECT_NE(loadError(PARALLAX_TEST_OUTPUT_DIR).find("is a folder"), std::string::npos);
}

TEST(HrtfSet, DamagedKemarCopies)
{
  PX_REQUIRE_KEMAR(0);
  const std::string bytes = readAll(PARALLAX_KEMAR_SOFA);
  ASSERT_GT(bytes.size(), 1000u);

  // A different convention (same length, so the HDF5 structure stays intact).
  std::string wrong = bytes;
  const std::string convention = "SimpleFreeFieldHRIR";
  std::size_t at = wrong.find(convention);
  ASSERT_NE(at, std::string::npos);
  for (; at != std::string::npos; at = wrong.find(convention, at + 1))
  {
    wrong.replace(at, convention.size(), "GeneralFIRxxxxxxxxx");
  }
  const std::string conventionFile = parallax::test::outputPath("convention.sofa");
  writeAll(conventionFile, wrong);
  const std::string conventionError = loadError(conventionFile);
  EXPECT_NE(conventionError.find("convention.sofa: wrong convention"), std::string::npos)
    << conventionError;
  EXPECT_NE(conventionError.find("GeneralFIRxxxxxxxxx"), std::string::npos) << conventionError;

  // Truncated: the HDF5 signature is there, the data is not.
  const std::string truncated = parallax::test::outputPath("truncated.sofa");
  writeAll(truncated, bytes.substr(0, bytes.size() / 3));
  const std::string truncatedError = loadError(truncated);
  EXPECT_NE(truncatedError.find("truncated.sofa: "), std::string::npos) << truncatedError;

  // A bad resampling request.
  try
  {
    HrtfSet::load(PARALLAX_KEMAR_SOFA, 100);
    ADD_FAILURE() << "resampling to 100 Hz was accepted";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("cannot resample to 100"), std::string::npos);
  }
}

TEST(HrtfSet, InMemorySetChecksItsData)
{
  std::vector<parallax::HrtfDirection> dirs(2);
  EXPECT_THROW(HrtfSet(48000, 4, dirs, std::vector<float>(15)), Error);
  EXPECT_NO_THROW(HrtfSet(48000, 4, dirs, std::vector<float>(16)));
}

TEST(HrtfSet, DirectionsSourceForTheView)
{
  PX_REQUIRE_KEMAR(0);
  vtkNew<vtkPxHrtfDirectionsSource> source;
  source->SetFileName(PARALLAX_KEMAR_SOFA);
  source->SetRadius(2.0);
  source->Update();
  vtkPolyData* out = source->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), 710);
  EXPECT_EQ(out->GetNumberOfVerts(), 710);
  auto* itd = out->GetPointData()->GetArray("itd_ms");
  auto* az = out->GetPointData()->GetArray("azimuth");
  ASSERT_NE(itd, nullptr);
  ASSERT_NE(az, nullptr);
  // The direction at SOFA azimuth 90 (left) lies at -x in the head frame, radius 2.
  const int left = kemarSet->nearest(90, 0);
  double p[3];
  out->GetPoint(left, p);
  EXPECT_NEAR(p[0], -2.0, 1e-6);
  EXPECT_NEAR(p[1], 0.0, 1e-6);
  EXPECT_NEAR(p[2], 0.0, 1e-6);
  EXPECT_GT(itd->GetTuple1(left), 0.6);

  vtkNew<vtkPxHrtfDirectionsSource> bad;
  bad->SetFileName("/no/such.sofa");
  bad->Update();
  EXPECT_EQ(bad->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_NE(bad->ErrorText().find("/no/such.sofa: no such file"), std::string::npos);
}
