// SPDX-License-Identifier: GPL-3.0-or-later
// TRC and marker CSV: the shared real files, the quirks of real files, round trips, errors.
#include "pxError.h"
#include "pxMarkerCsv.h"
#include "pxMarkerTrial.h"
#include "pxMocapReaders.h"
#include "pxReaderRegistry.h"
#include "pxTrcFile.h"

#include <gtest/gtest.h>

#include <vtkAlgorithm.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace
{
using parallax::MarkerTrial;

std::string shared(const std::string& name)
{
  return std::string(PARALLAX_SHARED_DATA_DIR) + "/mocap/" + name;
}

std::string temp(const std::string& name)
{
  std::filesystem::create_directories(PARALLAX_TEST_OUTPUT_DIR);
  return std::string(PARALLAX_TEST_OUTPUT_DIR) + "/mocap-" + name;
}

std::string write(const std::string& name, const std::string& text)
{
  const std::string path = temp(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

#define REQUIRE_FILE(path)                                                                         \
  if (!std::ifstream(path).good())                                                                 \
  {                                                                                                \
    GTEST_SKIP() << "shared data file absent: " << (path);                                         \
  }

std::size_t invalid(const MarkerTrial& t)
{
  std::size_t n = 0;
  for (std::size_t f = 0; f < t.Frames; ++f)
  {
    for (std::size_t m = 0; m < t.markerCount(); ++m)
    {
      n += t.valid(f, m) ? 0 : 1;
    }
  }
  return n;
}

bool has(const std::vector<std::string>& warnings, const std::string& quirk)
{
  return std::any_of(warnings.begin(),
    warnings.end(),
    [&](const std::string& w) { return w.rfind(quirk + ":", 0) == 0; });
}

void expectSame(const MarkerTrial& a, const MarkerTrial& b)
{
  ASSERT_EQ(a.Frames, b.Frames);
  ASSERT_EQ(a.Labels, b.Labels);
  EXPECT_EQ(a.FirstFrame, b.FirstFrame);
  EXPECT_NEAR(a.Rate, b.Rate, 1e-6 * a.Rate);
  EXPECT_EQ(a.Units, b.Units);
  for (std::size_t k = 0; k < a.Positions.size(); ++k)
  {
    const float x = a.Positions[k];
    const float y = b.Positions[k];
    ASSERT_EQ(std::isnan(x), std::isnan(y)) << k;
    if (!std::isnan(x))
    {
      ASSERT_EQ(x, y) << k; // %.9g keeps every float
    }
  }
}

TEST(TrcReader, SharedFiles)
{
  {
    const std::string path = shared("BTKData/T.trc");
    REQUIRE_FILE(path);
    const MarkerTrial t = parallax::readTrc(path);
    EXPECT_EQ(t.Frames, 89u);
    EXPECT_EQ(t.markerCount(), 41u);
    EXPECT_DOUBLE_EQ(t.Rate, 30.0);
    EXPECT_EQ(t.Units, "mm");
    EXPECT_EQ(t.Labels[0], "RFHD");
    EXPECT_EQ(invalid(t), 0u); // complete T-pose
    EXPECT_FLOAT_EQ(t.position(0, 0)[0], -336.42437f);
    EXPECT_FLOAT_EQ(t.position(0, 0)[1], 1639.63722f);
    EXPECT_FLOAT_EQ(t.position(0, 0)[2], -22.06800f);
  }
  {
    const std::string path = shared("BTKData/Gait.trc");
    REQUIRE_FILE(path);
    std::vector<std::string> warnings;
    const MarkerTrial t = parallax::readTrc(path, &warnings);
    EXPECT_EQ(t.Frames, 487u);
    // NumMarkers says 66, the label line names 33, some rows carry data for 105 markers.
    EXPECT_EQ(t.markerCount(), 105u);
    EXPECT_TRUE(has(warnings, "trc-marker-count"));
    EXPECT_EQ(t.Labels[32], "PX");
    EXPECT_EQ(t.Labels[33], "M34");
    EXPECT_DOUBLE_EQ(t.Rate, 100.0);
    EXPECT_EQ(t.Labels[0], "R.Shoulder");
    for (std::size_t m = 0; m < 33; ++m)
    {
      EXPECT_FALSE(t.valid(0, m)) << m; // the labelled markers are blank in the first row
    }
    EXPECT_GT(invalid(t), 0u);
    EXPECT_LT(invalid(t), t.Frames * t.markerCount());
  }
  for (const auto& [name, frames, markers] : { std::tuple<const char*, std::size_t, std::size_t>{
                                                 "opensim-models/subject01_static.trc", 300, 49 },
         std::tuple<const char*, std::size_t, std::size_t>{
           "opensim-models/subject01_walk1.trc", 151, 41 } })
  {
    const std::string path = shared(name);
    REQUIRE_FILE(path);
    const MarkerTrial t = parallax::readTrc(path);
    EXPECT_EQ(t.Frames, frames) << name;
    EXPECT_EQ(t.markerCount(), markers) << name;
    EXPECT_DOUBLE_EQ(t.Rate, 60.0);
    EXPECT_EQ(t.Labels[0], "R.ASIS");
  }
  {
    const std::string path = shared("opensim-models/subject01_walk1.trc");
    REQUIRE_FILE(path);
    const MarkerTrial t = parallax::readTrc(path);
    EXPECT_FLOAT_EQ(t.position(0, 0)[0], 617.247620f);
    EXPECT_FLOAT_EQ(t.position(0, 1)[2], -88.909790f);
  }
}

TEST(TrcReader, TruncatedHeaderIsAnErrorNamingTheFile)
{
  const std::string path = std::string(PARALLAX_TEST_DATA_DIR) + "/Mocap/Truncated.trc";
  try
  {
    parallax::readTrc(path);
    FAIL() << "accepted";
  }
  catch (const parallax::Error& e)
  {
    EXPECT_EQ(e.subject(), path);
    EXPECT_NE(e.reason().find("truncated"), std::string::npos);
  }
}

TEST(TrcReader, RealFileQuirks)
{
  // Spaces instead of tabs, metres, fewer rows than NumFrames.
  const std::string spaces = write("spaces.trc",
    "PathFileType 4 (X/Y/Z) spaces.trc\n"
    "DataRate CameraRate NumFrames NumMarkers Units OrigDataRate OrigDataStartFrame OrigNumFrames\n"
    "200 200 5 2 m 200 1 5\n"
    "Frame# Time A B\n"
    "X1 Y1 Z1 X2 Y2 Z2\n"
    "\n"
    "7 0.000 0.1 0.2 0.3 1 2 3\n"
    "8 0.005 0.4 0.5 0.6 4 5 6\n");
  std::vector<std::string> warnings;
  const MarkerTrial s = parallax::readTrc(spaces, &warnings);
  EXPECT_EQ(s.Frames, 2u);
  EXPECT_EQ(s.FirstFrame, 7);
  EXPECT_EQ(s.Units, "m");
  EXPECT_DOUBLE_EQ(s.Rate, 200.0);
  EXPECT_TRUE(has(warnings, "trc-fewer-rows"));
  EXPECT_FLOAT_EQ(s.position(1, 1)[2], 6.0f);

  // Tabs with blanks, a trailing tab, a variable-width (truncated) row, CRLF endings.
  const std::string tabs = write("tabs.trc",
    "PathFileType\t4\t(X/Y/Z)\ttabs.trc\r\n"
    "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\r\n"
    "100\t100\t3\t3\tmm\r\n"
    "Frame#\tTime\tA\t\t\tB\t\t\tC\t\t\t\r\n"
    "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\tX3\tY3\tZ3\r\n"
    "\r\n"
    "1\t0.00\t1\t2\t3\t\t\t\t7\t8\t9\t\r\n"
    "2\t0.01\t1\t2\r\n"
    "3\t0.02\t1\t2\t3\t4\t5\t6\r\n");
  const MarkerTrial t = parallax::readTrc(tabs);
  ASSERT_EQ(t.Frames, 3u);
  ASSERT_EQ(t.markerCount(), 3u);
  EXPECT_TRUE(t.valid(0, 0));
  EXPECT_FALSE(t.valid(0, 1)); // blanks
  EXPECT_TRUE(t.valid(0, 2));
  EXPECT_FALSE(t.valid(1, 0)); // two of three coordinates: missing, never half a point
  EXPECT_FALSE(t.valid(1, 2)); // row too short
  EXPECT_TRUE(t.valid(2, 1));
  EXPECT_FALSE(t.valid(2, 2));
  EXPECT_TRUE(std::isnan(t.position(0, 1)[0]));

  // A bad number names the line and column.
  const std::string bad = write("bad.trc",
    "PathFileType\t4\t(X/Y/Z)\tbad.trc\n"
    "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\n"
    "100\t100\t1\t1\tmm\n"
    "Frame#\tTime\tA\n"
    "\t\tX1\tY1\tZ1\n"
    "1\t0\t1\tabc\t3\n");
  try
  {
    parallax::readTrc(bad);
    FAIL() << "accepted";
  }
  catch (const parallax::Error& e)
  {
    EXPECT_NE(e.reason().find("line 6"), std::string::npos) << e.what();
    EXPECT_NE(e.reason().find("abc"), std::string::npos) << e.what();
  }
}

MarkerTrial sample()
{
  MarkerTrial t;
  t.Labels = { "LASI", "RASI", "with,comma" };
  t.Rate = 250.0;
  t.FirstFrame = 11;
  t.Units = "mm";
  t.resize(20, 3);
  for (std::size_t f = 0; f < 20; ++f)
  {
    for (std::size_t m = 0; m < 3; ++m)
    {
      if ((f + m) % 5 == 0)
      {
        continue; // invalid
      }
      float* p = t.position(f, m);
      p[0] = 0.1f * static_cast<float>(f) + 1e-3f;
      p[1] = -1234.56789f + static_cast<float>(m);
      p[2] = 1.0f / 3.0f * static_cast<float>(f + 1);
    }
  }
  return t;
}

TEST(MarkerText, TrcAndCsvRoundTrips)
{
  const MarkerTrial t = sample();
  const std::string trc = temp("roundtrip.trc");
  parallax::writeTrc(trc, t);
  expectSame(t, parallax::readTrc(trc));
  const std::string csv = temp("roundtrip.csv");
  parallax::writeMarkerCsv(csv, t);
  expectSame(t, parallax::readMarkerCsv(csv));
  expectSame(t, parallax::readMarkerTrial(csv));
  // The documented columns, empty cells for invalid samples.
  std::ifstream in(csv);
  std::string comment, head, first;
  std::getline(in, comment);
  std::getline(in, head);
  std::getline(in, first);
  EXPECT_EQ(comment.rfind("# parallax-markers", 0), 0u);
  EXPECT_EQ(head,
    "frame,time,LASI_x,LASI_y,LASI_z,RASI_x,RASI_y,RASI_z,\"with,comma_x\","
    "\"with,comma_y\",\"with,comma_z\"");
  EXPECT_EQ(first.substr(0, 14), "11,0.000000,,,");
}

TEST(MarkerText, CsvWithoutCommentDerivesTheRate)
{
  const std::string path =
    write("plain.csv", "frame,time,A_x,A_y,A_z\n1,0.0,1,2,3\n2,0.01,,,\n3,0.02,4,5,6\n");
  const MarkerTrial t = parallax::readMarkerCsv(path);
  EXPECT_EQ(t.Frames, 3u);
  EXPECT_NEAR(t.Rate, 100.0, 1e-9);
  EXPECT_FALSE(t.valid(1, 0));
  EXPECT_FLOAT_EQ(t.position(2, 0)[1], 5.0f);
  EXPECT_THROW(
    parallax::readMarkerCsv(write("bad1.csv", "frame,time,A_x,B_y,A_z\n")), parallax::Error);
  EXPECT_THROW(parallax::readMarkerCsv(write("bad2.csv", "frame,time,A_x,A_y,A_z\n1,0,1,2\n")),
    parallax::Error);
  EXPECT_THROW(parallax::readMarkerCsv(write("bad3.csv", "")), parallax::Error);
}
// The rule that keeps generic CSV files from being taken for marker trials (docs/user/mocap.md).
TEST(MarkerText, CsvSniffTellsMarkerFilesFromOtherCsv)
{
  EXPECT_TRUE(parallax::isMarkerCsv(
    write("sniff1.csv", "# parallax-markers units=m rate=50\nframe,time,A_x,A_y,A_z\n")));
  EXPECT_TRUE(parallax::isMarkerCsv(write(
    "sniff2.csv", "frame,time,A_x,A_y,A_z,\"b,c\"_x,\"b,c\"_y,\"b,c\"_z\r\n1,0,1,2,3,4,5,6\r\n")));
  EXPECT_TRUE(parallax::isMarkerCsv(write("sniff3.csv",
    "\xEF\xBB\xBF"
    "frame,time,A_x,A_y,A_z\n")));
  EXPECT_FALSE(parallax::isMarkerCsv(write("sniff4.csv", "x,y,z\n1,2,3\n")));
  EXPECT_FALSE(parallax::isMarkerCsv(write("sniff5.csv", "lat,lon,name\n52.5,13.4,Berlin\n")));
  EXPECT_FALSE(parallax::isMarkerCsv(write("sniff6.csv", "frame,time,A_x,A_y\n")));
  EXPECT_FALSE(parallax::isMarkerCsv(write("sniff7.csv", "frame,time,A_x,B_y,A_z\n")));
  EXPECT_FALSE(parallax::isMarkerCsv(write("sniff8.csv", "frame,time\n1,0\n")));
  EXPECT_FALSE(parallax::isMarkerCsv(write("sniff9.csv", "")));
  EXPECT_FALSE(parallax::isMarkerCsv(temp("no-such-file.csv")));
}

TEST(MarkerText, RegistryOpensMarkerCsvAndPassesOtherCsvOn)
{
  const std::string markers = write("registry-markers.csv",
    "frame,time,A_x,A_y,A_z,B_x,B_y,B_z\n1,0.0,1,2,3,,,\n2,0.01,4,5,6,7,8,9\n");
  const std::string other = write("registry-other.csv", "x,y,z\n1,2,3\n");
  {
    // Alone: a marker CSV opens, another CSV fails with the rule in the reason.
    parallax::ReaderRegistry registry;
    parallax::registerMocapReaders(registry);
    vtkSmartPointer<vtkDataObject> data = registry.read(markers);
    auto* poly = vtkPolyData::SafeDownCast(data);
    ASSERT_NE(poly, nullptr);
    ASSERT_EQ(poly->GetNumberOfPoints(), 2);
    double p[3];
    poly->GetPoint(0, p);
    EXPECT_DOUBLE_EQ(p[0], 1.0);
    EXPECT_DOUBLE_EQ(p[2], 3.0);
    EXPECT_EQ(poly->GetPointData()->GetArray("Valid")->GetTuple1(1), 0.0);
    try
    {
      registry.read(other);
      FAIL() << "a generic CSV was read as markers";
    }
    catch (const parallax::Error& e)
    {
      EXPECT_NE(std::string(e.what()).find("registry-other.csv"), std::string::npos);
      EXPECT_NE(std::string(e.what()).find("not a marker CSV"), std::string::npos) << e.what();
    }
    // A broken marker CSV names its own problem.
    const std::string broken = write("registry-broken.csv", "frame,time,A_x,A_y,A_z\n1,0,1,zz,3\n");
    EXPECT_THROW(registry.read(broken), parallax::Error);
  }
  for (const bool before : { true, false })
  {
    // With another CSV reader, registered before or after: other CSV files go to it, marker
    // files to the marker reader (ReaderEntry::Sniff), whatever the order.
    SCOPED_TRACE(before ? "other reader registered before" : "other reader registered after");
    parallax::ReaderRegistry registry;
    int previousCalls = 0;
    const parallax::ReaderEntry otherEntry{ "other CSV",
      { ".csv", ".txt" },
      [&previousCalls](const std::string& path) -> vtkSmartPointer<vtkAlgorithm>
      {
        ++previousCalls;
        throw parallax::Error(path, "the other CSV reader was asked");
      },
      nullptr };
    if (before)
    {
      registry.add(otherEntry);
    }
    parallax::registerMocapReaders(registry);
    if (!before)
    {
      registry.add(otherEntry);
    }
    ASSERT_NE(registry.find(markers), nullptr);
    EXPECT_NE(registry.find(markers)->Name.find("Marker CSV"), std::string::npos);
    ASSERT_NE(registry.find(other), nullptr);
    EXPECT_EQ(registry.find(other)->Name, "other CSV");
    EXPECT_NO_THROW(registry.read(markers));
    EXPECT_EQ(previousCalls, 0);
    try
    {
      registry.read(other);
      FAIL() << "no error";
    }
    catch (const parallax::Error& e)
    {
      EXPECT_NE(std::string(e.what()).find("the other CSV reader was asked"), std::string::npos);
    }
    EXPECT_EQ(previousCalls, 1);
    EXPECT_EQ(registry.find("a.txt")->Name, "other CSV");
  }
}
} // namespace
