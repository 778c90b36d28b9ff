// SPDX-License-Identifier: GPL-3.0-or-later
// The exploration readers on the shared datasets: dimensions, spacing and ranges as stated in
// ../shared/data/datasets/PROVENANCE.md and as VTK's own readers (vtkpython) report them.
#include "pxError.h"
#include "pxExplorationReaders.h"
#include "pxReaderRegistry.h"
#include "vtkPxLASReader.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

using namespace parallax;

namespace
{
const std::string Shared = PARALLAX_SHARED_DATA_DIR "/datasets/";

std::string shared(const std::string& relative)
{
  return Shared + relative;
}

#define REQUIRE_SHARED(path)                                                                       \
  if (!std::filesystem::exists(path))                                                              \
  {                                                                                                \
    GTEST_SKIP() << "shared data file missing: " << (path);                                        \
  }

ReaderRegistry& registry()
{
  static ReaderRegistry r = []
  {
    ReaderRegistry reg;
    registerExplorationReaders(reg);
    return reg;
  }();
  return r;
}

vtkSmartPointer<vtkImageData> readImage(const std::string& path)
{
  vtkSmartPointer<vtkDataObject> data = registry().read(path);
  auto image = vtkSmartPointer<vtkImageData>(vtkImageData::SafeDownCast(data));
  EXPECT_NE(image, nullptr) << path;
  return image;
}

void expectImage(vtkImageData* image,
  int nx,
  int ny,
  int nz,
  double sx,
  double sy,
  double sz,
  double lo,
  double hi,
  int type)
{
  ASSERT_NE(image, nullptr);
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], nx);
  EXPECT_EQ(dims[1], ny);
  EXPECT_EQ(dims[2], nz);
  double spacing[3];
  image->GetSpacing(spacing);
  EXPECT_NEAR(spacing[0], sx, 1e-6);
  EXPECT_NEAR(spacing[1], sy, 1e-6);
  EXPECT_NEAR(spacing[2], sz, 1e-6);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  ASSERT_NE(scalars, nullptr);
  EXPECT_EQ(scalars->GetDataType(), type);
  double range[2];
  scalars->GetRange(range);
  EXPECT_EQ(range[0], lo);
  EXPECT_EQ(range[1], hi);
}
} // namespace

TEST(ExplorationReaders, NrrdHeadsq)
{
  const std::string path = shared("volumes/headsq/quarter.nhdr");
  REQUIRE_SHARED(path);
  // PROVENANCE: 64 x 64 x 93 int16, spacing 3.2 x 3.2 x 1.5, range 0-3926.
  auto image = readImage(path);
  expectImage(image, 64, 64, 93, 3.2, 3.2, 1.5, 0, 3926, VTK_SHORT);
  // vtkpython (vtkNrrdReader) gives 605 at voxel (10, 20, 30).
  EXPECT_EQ(image->GetScalarComponentAsDouble(10, 20, 30, 0), 605.0);
}

TEST(ExplorationReaders, MetaImageHeadMR)
{
  const std::string path = shared("volumes/HeadMRVolume.mhd");
  REQUIRE_SHARED(path);
  // PROVENANCE: 48 x 62 x 42 uint8, spacing 4 mm; the range 0-255 and voxel (10, 20, 30) = 32
  // as vtkpython's vtkMetaImageReader reads them.
  auto image = readImage(path);
  expectImage(image, 48, 62, 42, 4, 4, 4, 0, 255, VTK_UNSIGNED_CHAR);
  EXPECT_EQ(image->GetScalarComponentAsDouble(10, 20, 30, 0), 32.0);
}

TEST(ExplorationReaders, LegacyStructuredPointsStillRead)
{
  const std::string path = shared("volumes/ironProt.vtk");
  REQUIRE_SHARED(path);
  ReaderRegistry all;
  ReaderRegistry::registerBuiltins(all);
  registerExplorationReaders(all);
  vtkSmartPointer<vtkDataObject> data = all.read(path);
  auto* image = vtkImageData::SafeDownCast(data);
  // PROVENANCE: 68 x 68 x 68 uint8; range 0-255.
  expectImage(image, 68, 68, 68, 1, 1, 1, 0, 255, VTK_UNSIGNED_CHAR);
}

TEST(ExplorationReaders, DicomSeriesThroughGdcm)
{
  const std::string first = shared("volumes/DICOM_Stack/1-1.dcm");
  REQUIRE_SHARED(first);
  // PROVENANCE: 3 parallel axial slices, 512 x 512 uint16, 0.977 mm pixels, z = 12 / 0 / -12.
  const DicomSeries series = DicomSeries::find(first);
  ASSERT_EQ(series.Files.size(), 3u);
  EXPECT_NEAR(series.SliceSpacing, 12.0, 1e-6);
  auto image = readImage(first);
  expectImage(image, 512, 512, 3, 0.9765625, 0.9765625, 12.0, 0, 346, VTK_UNSIGNED_SHORT);
  double bounds[6];
  image->GetBounds(bounds);
  EXPECT_NEAR(bounds[4], -12.0, 1e-6); // sorted along the normal: z from -12 to 12
  EXPECT_NEAR(bounds[5], 12.0, 1e-6);
  // Any file of the series, or the folder, gives the same series.
  EXPECT_EQ(DicomSeries::find(shared("volumes/DICOM_Stack/1-3.dcm")).Files, series.Files);
  EXPECT_EQ(DicomSeries::find(shared("volumes/DICOM_Stack")).Files, series.Files);
  // The registry opens the folder itself (CLI, scene files, Python).
  auto folder = readImage(shared("volumes/DICOM_Stack"));
  ASSERT_NE(folder, nullptr);
  expectImage(folder, 512, 512, 3, 0.9765625, 0.9765625, 12.0, 0, 346, VTK_UNSIGNED_SHORT);
}

TEST(ExplorationReaders, DicomErrors)
{
  const std::string dir = PARALLAX_TEST_OUTPUT_DIR "/exploration-nodicom";
  std::filesystem::create_directories(dir);
  const std::string fake = dir + "/fake.dcm";
  std::ofstream(fake) << "this is not DICOM";
  EXPECT_THROW(DicomSeries::find(fake), Error);
  try
  {
    registry().read(fake);
    FAIL() << "a text file read as DICOM";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("fake.dcm"), std::string::npos) << e.what();
  }
}

TEST(ExplorationReaders, LasHeaderAndPoints)
{
  const std::string path = shared("pointclouds/simple.las");
  REQUIRE_SHARED(path);
  vtkNew<vtkPxLASReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  // PROVENANCE: LAS 1.2, point format 3, 1,065 points, X 635,619.85-638,982.55,
  // Y 848,899.70-853,535.43, Z 406.6-586.4. Scale 0.01 and generating software "TerraScan"
  // as laspy 2.5.4 reads the header.
  EXPECT_EQ(reader->GetVersionMajor(), 1);
  EXPECT_EQ(reader->GetVersionMinor(), 2);
  EXPECT_EQ(reader->GetPointDataFormat(), 3);
  EXPECT_EQ(reader->GetPointDataRecordLength(), 34);
  EXPECT_EQ(reader->GetNumberOfPointRecords(), 1065);
  EXPECT_EQ(reader->GetGeneratingSoftware(), "TerraScan");
  EXPECT_DOUBLE_EQ(reader->GetScale()[0], 0.01);
  const double* hb = reader->GetHeaderBounds();
  EXPECT_NEAR(hb[0], 635619.85, 1e-6);
  EXPECT_NEAR(hb[1], 638982.55, 1e-6);
  EXPECT_NEAR(hb[2], 848899.70, 1e-6);
  EXPECT_NEAR(hb[3], 853535.43, 1e-6);
  EXPECT_NEAR(hb[4], 406.59, 1e-6);
  EXPECT_NEAR(hb[5], 586.38, 1e-6);
  vtkPolyData* cloud = reader->GetOutput();
  ASSERT_EQ(cloud->GetNumberOfPoints(), 1065);
  EXPECT_EQ(cloud->GetNumberOfVerts(), 1065);
  // The points' own bounds agree with the header's to the coordinate resolution (0.01).
  double b[6];
  cloud->GetBounds(b);
  for (int i = 0; i < 6; ++i)
  {
    EXPECT_NEAR(b[i], hb[i], 0.005) << i;
  }
  // The first record, as laspy 2.5.4 reads it.
  double p[3];
  cloud->GetPoint(0, p);
  EXPECT_NEAR(p[0], 637012.24, 1e-6);
  EXPECT_NEAR(p[1], 849028.31, 1e-6);
  EXPECT_NEAR(p[2], 431.66, 1e-6);
  vtkPointData* pd = cloud->GetPointData();
  EXPECT_EQ(pd->GetArray("Intensity")->GetTuple1(0), 143);
  EXPECT_EQ(pd->GetArray("Classification")->GetTuple1(0), 1);
  EXPECT_NEAR(pd->GetArray("GpsTime")->GetTuple1(0), 245380.78254962614, 1e-8);
  // laspy: intensity 0..254, classes {1, 2}, return numbers up to 4, red up to 249 (8-bit
  // values stored as they are, so the reader keeps them).
  double r[2];
  pd->GetArray("Intensity")->GetRange(r);
  EXPECT_EQ(r[0], 0);
  EXPECT_EQ(r[1], 254);
  pd->GetArray("Classification")->GetRange(r);
  EXPECT_EQ(r[0], 1);
  EXPECT_EQ(r[1], 2);
  pd->GetArray("ReturnNumber")->GetRange(r);
  EXPECT_EQ(r[1], 4);
  vtkDataArray* rgb = pd->GetScalars();
  ASSERT_NE(rgb, nullptr);
  EXPECT_EQ(rgb->GetNumberOfComponents(), 3);
  EXPECT_EQ(rgb->GetComponent(0, 0), 68);
  EXPECT_EQ(rgb->GetComponent(0, 1), 77);
  EXPECT_EQ(rgb->GetComponent(0, 2), 88);
  rgb->GetRange(r, 0);
  EXPECT_EQ(r[1], 249);
}

TEST(ExplorationReaders, LasDamagedFilesFailClearly)
{
  const std::string path = shared("pointclouds/simple.las");
  REQUIRE_SHARED(path);
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string dir = PARALLAX_TEST_OUTPUT_DIR;
  std::filesystem::create_directories(dir);
  auto expectError = [](const std::string& file, const std::string& needle)
  {
    try
    {
      registry().read(file);
      FAIL() << file << " was read";
    }
    catch (const Error& e)
    {
      const std::string what = e.what();
      EXPECT_NE(what.find(file), std::string::npos) << what;
      EXPECT_NE(what.find(needle), std::string::npos) << what;
    }
  };
  const std::string truncated = dir + "/exploration-truncated.las";
  std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  expectError(truncated, "truncated");
  const std::string notLas = dir + "/exploration-not.las";
  std::ofstream(notLas, std::ios::binary) << "LASX" << std::string(400, '\0');
  expectError(notLas, "LASF");
  std::string badFormat = bytes;
  badFormat[104] = 9; // point format 9 does not exist in LAS 1.2
  const std::string format = dir + "/exploration-format.las";
  std::ofstream(format, std::ios::binary) << badFormat;
  expectError(format, "point data format 9");
}

namespace
{
template<typename T>
void put(std::string& b, std::size_t at, T v)
{
  std::memcpy(&b[at], &v, sizeof v);
}
} // namespace

TEST(ExplorationReaders, Las14PointFormat7)
{
  // A LAS 1.4 file written here by the specification (R15, tables 3 and 13): 375-byte header,
  // point format 7 (30 bytes of format 6 + RGB = 36), two points, scale 0.001, offset 1000.
  std::string b(375 + 2 * 36, '\0');
  std::memcpy(&b[0], "LASF", 4);
  b[24] = 1;
  b[25] = 4;
  put<std::uint16_t>(b, 94, 375);
  put<std::uint32_t>(b, 96, 375);
  b[104] = 7;
  put<std::uint16_t>(b, 105, 36);
  put<std::uint32_t>(b, 107, 0); // legacy count 0: the 64-bit count at 247 holds it
  for (int i = 0; i < 3; ++i)
  {
    put<double>(b, 131 + 8 * i, 0.001);
    put<double>(b, 155 + 8 * i, 1000.0);
  }
  put<std::uint64_t>(b, 247, 2);
  for (int k = 0; k < 2; ++k)
  {
    const std::size_t r = 375 + 36 * static_cast<std::size_t>(k);
    put<std::int32_t>(b, r, 1500 + k);     // x = 1001.5 (+0.001)
    put<std::int32_t>(b, r + 4, -2000);    // y = 998
    put<std::int32_t>(b, r + 8, 250);      // z = 1000.25
    put<std::uint16_t>(b, r + 12, 4000);   // intensity
    b[r + 14] = static_cast<char>(0x32);   // return 2 of 3
    b[r + 16] = 6;                         // class 6 (building)
    put<std::int16_t>(b, r + 18, -1000);   // scan angle -6 degrees (0.006 per unit)
    put<std::uint16_t>(b, r + 20, 77);     // point source
    put<double>(b, r + 22, 123.5);         // GPS time
    put<std::uint16_t>(b, r + 30, 0xff00); // red (16 bits)
    put<std::uint16_t>(b, r + 32, 0x8000); // green
    put<std::uint16_t>(b, r + 34, 0x0100); // blue
  }
  const std::string path = PARALLAX_TEST_OUTPUT_DIR "/exploration-14.las";
  std::filesystem::create_directories(PARALLAX_TEST_OUTPUT_DIR);
  std::ofstream(path, std::ios::binary) << b;
  vtkNew<vtkPxLASReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  EXPECT_EQ(reader->GetVersionMinor(), 4);
  EXPECT_EQ(reader->GetPointDataFormat(), 7);
  ASSERT_EQ(reader->GetNumberOfPointRecords(), 2);
  vtkPolyData* cloud = reader->GetOutput();
  double p[3];
  cloud->GetPoint(1, p);
  EXPECT_NEAR(p[0], 1001.501, 1e-9);
  EXPECT_NEAR(p[1], 998.0, 1e-9);
  EXPECT_NEAR(p[2], 1000.25, 1e-9);
  vtkPointData* pd = cloud->GetPointData();
  EXPECT_EQ(pd->GetArray("Intensity")->GetTuple1(0), 4000);
  EXPECT_EQ(pd->GetArray("ReturnNumber")->GetTuple1(0), 2);
  EXPECT_EQ(pd->GetArray("NumberOfReturns")->GetTuple1(0), 3);
  EXPECT_EQ(pd->GetArray("Classification")->GetTuple1(0), 6);
  EXPECT_NEAR(pd->GetArray("ScanAngle")->GetTuple1(0), -6.0, 1e-5);
  EXPECT_EQ(pd->GetArray("PointSourceId")->GetTuple1(0), 77);
  EXPECT_DOUBLE_EQ(pd->GetArray("GpsTime")->GetTuple1(0), 123.5);
  vtkDataArray* rgb = pd->GetScalars();
  ASSERT_NE(rgb, nullptr);
  EXPECT_EQ(rgb->GetComponent(0, 0), 0xff); // 16-bit colours keep their high byte
  EXPECT_EQ(rgb->GetComponent(0, 1), 0x80);
  EXPECT_EQ(rgb->GetComponent(0, 2), 0x01);
}
