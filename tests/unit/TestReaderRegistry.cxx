// SPDX-License-Identifier: GPL-3.0-or-later
// Readers against the counts documented in the data's PROVENANCE (tests/data/README.md).
#include "pxDatasetInfo.h"
#include "pxError.h"
#include "pxReaderRegistry.h"
#include "pxReporter.h"
#include "vtkPxOutputWindow.h"

#include <vtkAppendFilter.h>
#include <vtkDataObject.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkRTAnalyticSource.h>
#include <vtkSphereSource.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace parallax;
namespace fs = std::filesystem;

namespace
{
std::string data(const std::string& name)
{
  return std::string(PARALLAX_TEST_DATA_DIR) + "/" + name;
}

fs::path scratch()
{
  fs::path dir =
    fs::path(PARALLAX_TEST_OUTPUT_DIR) /
    ("io-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  fs::create_directories(dir);
  return dir;
}

vtkPolyData* poly(const vtkSmartPointer<vtkDataObject>& d)
{
  auto* p = vtkPolyData::SafeDownCast(d);
  EXPECT_NE(p, nullptr);
  return p;
}

std::string errorOf(const std::string& path)
{
  try
  {
    ReaderRegistry::instance().read(path);
  }
  catch (const Error& e)
  {
    return e.what();
  }
  return "";
}

void writeFile(const fs::path& p, const std::string& content)
{
  std::ofstream(p, std::ios::binary) << content;
}
} // namespace

TEST(ReaderRegistry, KnowsTheRequiredFormats)
{
  const auto& r = ReaderRegistry::instance();
  for (const char* ext :
    { ".vtp", ".vtu", ".vti", ".vtk", ".stl", ".obj", ".ply", ".off", ".om", ".pcd" })
  {
    EXPECT_NE(r.find(std::string("x") + ext), nullptr) << ext;
  }
  EXPECT_NE(r.find("MESH.STL"), nullptr) << "extensions are case-insensitive";
  EXPECT_EQ(r.find("notes.txt"), nullptr);
  EXPECT_NE(r.fileDialogFilter().find("*.pcd"), std::string::npos);
}

TEST(ReaderRegistry, LaterRegistrationWins)
{
  ReaderRegistry r;
  ReaderRegistry::registerBuiltins(r);
  r.add({ "Plugin STL", { ".STL" }, ReaderRegistry::instance().find("a.stl")->Create, {} });
  EXPECT_EQ(r.find("a.stl")->Name, "Plugin STL");
}

TEST(ReaderRegistry, ContentSniffDecidesSharedExtensionsInAnyOrder)
{
  const fs::path dir = scratch();
  const std::string markers = (dir / "markers.csv").string();
  const std::string other = (dir / "other.csv").string();
  std::ofstream(markers) << "frame,time,A_x,A_y,A_z\n";
  std::ofstream(other) << "lat,lon\n";
  const auto sniffMarkers = [](const std::string& path)
  {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    return line.rfind("frame,time,", 0) == 0;
  };
  const ReaderEntry markerEntry{ "Markers", { ".csv" }, nullptr, {}, false, sniffMarkers };
  const ReaderEntry plainEntry{ "Plain CSV", { ".csv" }, nullptr, {}, false, {} };
  for (const bool markerFirst : { true, false })
  {
    ReaderRegistry r;
    r.add(markerFirst ? markerEntry : plainEntry);
    r.add(markerFirst ? plainEntry : markerEntry);
    EXPECT_EQ(r.find(markers)->Name, "Markers") << "marker entry first: " << markerFirst;
    EXPECT_EQ(r.find(other)->Name, "Plain CSV") << "marker entry first: " << markerFirst;
  }
  // Alone, the declining entry is still found, so its Check can say why the file is not its kind.
  ReaderRegistry alone;
  alone.add(markerEntry);
  EXPECT_EQ(alone.find(other)->Name, "Markers");
  // A sniff that cannot read the file declines it.
  ReaderRegistry missing;
  missing.add(plainEntry);
  missing.add({ "Throws", { ".csv" }, nullptr, {}, false, [](const std::string&) -> bool {
                 throw std::runtime_error("unreadable");
               } });
  EXPECT_EQ(missing.find((dir / "absent.csv").string())->Name, "Plain CSV");
}

TEST(Readers, OpenMeshOff)
{
  auto d = ReaderRegistry::instance().read(data("cube1.off"));
  EXPECT_EQ(poly(d)->GetNumberOfPoints(), 7526);
  EXPECT_EQ(poly(d)->GetNumberOfPolys(), 15048);
}

TEST(Readers, OpenMeshOm)
{
  auto d = ReaderRegistry::instance().read(data("cylinder.om"));
  EXPECT_EQ(poly(d)->GetNumberOfPoints(), 66);
  EXPECT_EQ(poly(d)->GetNumberOfPolys(), 128);
  auto c = ReaderRegistry::instance().read(data("cube-minimal.om"));
  EXPECT_EQ(poly(c)->GetNumberOfPoints(), 8);
  EXPECT_EQ(poly(c)->GetNumberOfPolys(), 12);
}

TEST(Readers, PclBinaryWithNormalsAndColour)
{
  auto d = ReaderRegistry::instance().read(data("cloud_bin_0.pcd"));
  vtkPolyData* p = poly(d);
  EXPECT_EQ(p->GetNumberOfPoints(), 3903);
  EXPECT_EQ(p->GetNumberOfVerts(), 3903);
  ASSERT_NE(p->GetPointData()->GetNormals(), nullptr);
  ASSERT_NE(p->GetPointData()->GetScalars(), nullptr);
  EXPECT_EQ(p->GetPointData()->GetScalars()->GetNumberOfComponents(), 3);
}

TEST(Readers, PclOrganizedCloudDropsNaNPadding)
{
  const std::string mug = std::string(PARALLAX_SHARED_DATA_DIR) +
                          "/datasets/pointclouds/table_scene_mug_stereo_textured.pcd";
  if (!fs::exists(mug))
  {
    GTEST_SKIP() << "needs ../shared/data (not part of a user's clone): " << mug;
  }
  auto d = ReaderRegistry::instance().read(mug);
  const vtkIdType kept = poly(d)->GetNumberOfPoints();
  // 640 x 480 = 307,200 points, NaN-padded: fewer remain, all finite.
  EXPECT_GT(kept, 100000);
  EXPECT_LT(kept, 307200);
  double b[6];
  poly(d)->GetBounds(b);
  for (double v : b)
  {
    EXPECT_TRUE(std::isfinite(v));
  }
}

TEST(Readers, PlyWithNormalsAndColour)
{
  auto d = ReaderRegistry::instance().read(data("color.ply"));
  EXPECT_EQ(poly(d)->GetNumberOfPoints(), 3017);
  EXPECT_EQ(poly(d)->GetNumberOfPolys(), 5537);
  EXPECT_NE(poly(d)->GetPointData()->GetNormals(), nullptr);
}

TEST(Readers, BinaryStl)
{
  auto d = ReaderRegistry::instance().read(data("42400-IDGH.stl"));
  EXPECT_EQ(poly(d)->GetNumberOfPolys(), 11036);
  // vtkSTLReader merges coincident points: PROVENANCE gives 5,500 vertices after merging.
  EXPECT_EQ(poly(d)->GetNumberOfPoints(), 5500);
}

TEST(Readers, LegacyVtkStructuredPoints)
{
  auto d = ReaderRegistry::instance().read(data("ironProt.vtk"));
  auto* img = vtkImageData::SafeDownCast(d);
  ASSERT_NE(img, nullptr);
  int dims[3];
  img->GetDimensions(dims);
  EXPECT_EQ(dims[0], 68);
  EXPECT_EQ(dims[1], 68);
  EXPECT_EQ(dims[2], 68);
  const DatasetInfo info = DatasetInfo::describe(d);
  EXPECT_EQ(info.Points, 68 * 68 * 68);
  ASSERT_FALSE(info.Arrays.empty());
  EXPECT_EQ(info.Arrays[0].DataType, "unsigned char");
}

TEST(Readers, XmlPolyData)
{
  auto d = ReaderRegistry::instance().read(data("owl_decimated.vtp"));
  EXPECT_EQ(poly(d)->GetNumberOfPoints(), 12442);
  EXPECT_EQ(poly(d)->GetNumberOfPolys(), 24407);
}

TEST(Readers, XmlImageAndUnstructuredRoundTrip)
{
  const fs::path dir = scratch();
  vtkNew<vtkRTAnalyticSource> wavelet;
  wavelet->SetWholeExtent(0, 9, 0, 7, 0, 5);
  vtkNew<vtkXMLImageDataWriter> wi;
  wi->SetInputConnection(wavelet->GetOutputPort());
  wi->SetFileName((dir / "w.vti").c_str());
  ASSERT_EQ(wi->Write(), 1);
  auto imgData = ReaderRegistry::instance().read((dir / "w.vti").string());
  auto* img = vtkImageData::SafeDownCast(imgData);
  ASSERT_NE(img, nullptr);
  EXPECT_EQ(img->GetNumberOfPoints(), 10 * 8 * 6);

  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkAppendFilter> toGrid;
  toGrid->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkXMLUnstructuredGridWriter> wu;
  wu->SetInputConnection(toGrid->GetOutputPort());
  wu->SetFileName((dir / "s.vtu").c_str());
  ASSERT_EQ(wu->Write(), 1);
  sphere->Update();
  auto gridData = ReaderRegistry::instance().read((dir / "s.vtu").string());
  auto* grid = vtkUnstructuredGrid::SafeDownCast(gridData);
  ASSERT_NE(grid, nullptr);
  EXPECT_EQ(grid->GetNumberOfCells(), sphere->GetOutput()->GetNumberOfCells());
}

TEST(ReaderErrors, NameTheFileAndTheReason)
{
  const fs::path dir = scratch();
  EXPECT_NE(
    errorOf("/no/such/file.ply").find("/no/such/file.ply: no such file"), std::string::npos);
  EXPECT_NE(errorOf(dir.string()).find("is a directory"), std::string::npos);

  writeFile(dir / "empty.stl", "");
  EXPECT_NE(
    errorOf((dir / "empty.stl").string()).find("empty.stl: the file is empty"), std::string::npos);

  writeFile(dir / "notes.xyz", "1 2 3");
  EXPECT_NE(
    errorOf((dir / "notes.xyz").string()).find("unsupported file type '.xyz'"), std::string::npos);

  for (const char* name : { "garbage.vtp",
         "garbage.vtu",
         "garbage.ply",
         "garbage.off",
         "garbage.om",
         "garbage.pcd",
         "garbage.vtk",
         "garbage.obj",
         "garbage.stl" })
  {
    writeFile(dir / name, "this is not a mesh\n\x01\x02\x03 garbage garbage");
    const std::string msg = errorOf((dir / name).string());
    EXPECT_NE(msg.find(name), std::string::npos) << name << ": " << msg;
    EXPECT_FALSE(msg.empty()) << name << " was read without error";
  }

  // A truncated copy of a real binary file.
  std::ifstream in(data("color.ply"), std::ios::binary);
  std::string head(2000, '\0');
  in.read(head.data(), 2000);
  writeFile(dir / "truncated.ply", head);
  EXPECT_FALSE(errorOf((dir / "truncated.ply").string()).empty());

  // ASCII PLY files VTK's reader crashes on: truncated data, no x/y/z, faces without indices.
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 3\n";
  writeFile(dir / "short.ply",
    header + "property float x\nproperty float y\nproperty float z\n"
             "end_header\n1 2 3\n");
  EXPECT_NE(errorOf((dir / "short.ply").string()).find("ASCII data is truncated (1 lines"),
    std::string::npos);
  writeFile(dir / "nox.ply", header + "property float y\nend_header\n1\n2\n3\n");
  EXPECT_NE(errorOf((dir / "nox.ply").string()).find("lacks an x, y or z"), std::string::npos);
  writeFile(dir / "noindex.ply",
    header + "property float x\nproperty float y\nproperty float z\nelement face 1\n"
             "property list uchar int corners\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_NE(errorOf((dir / "noindex.ply").string()).find("no vertex_indices"), std::string::npos);
}

// VTK's legacy and PLY readers and OpenMesh read these truncated copies of real files without
// an error of their own (a global warning at most) and return part of the data; the registry
// must refuse them instead of showing silently wrong data.
TEST(ReaderErrors, TruncatedCopiesOfRealFilesAreRefused)
{
  NullReporter reporter;
  vtkPxOutputWindow::Install(&reporter); // as the CLI and the GUI do
  const fs::path dir = scratch();
  struct Case
  {
    const char* file;
    double keep; // fraction of the bytes kept
    const char* reason;
  };
  for (const Case& c : { Case{ "color.ply", 0.9999, "" },
         Case{ "ironProt.vtk", 0.5, "" },
         Case{ "cube1.off", 0.5, "faces, the file ends after" },
         Case{ "42400-IDGH.stl", 0.5, "triangles needs" } })
  {
    std::ifstream in(data(c.file), std::ios::binary);
    const std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_GT(all.size(), 100u) << c.file;
    const fs::path cut = dir / (std::string("cut-") + c.file);
    writeFile(cut, all.substr(0, static_cast<std::size_t>(c.keep * all.size())));
    const std::string msg = errorOf(cut.string());
    EXPECT_NE(msg.find(cut.filename().string()), std::string::npos) << c.file << ": " << msg;
    EXPECT_NE(msg.find(c.reason), std::string::npos) << c.file << ": " << msg;
    // The whole file still reads.
    EXPECT_TRUE(errorOf(data(c.file)).empty()) << c.file << ": " << errorOf(data(c.file));
  }
  vtkPxOutputWindow::Install(nullptr);
}

TEST(ReaderErrors, CancelledLoadIsReported)
{
  NullReporter cancelled;
  cancelled.cancel();
  try
  {
    ReaderRegistry::instance().read(data("cube1.off"), &cancelled);
    // OpenMesh reports progress only after parsing: a cancel then aborts at 50 %.
    FAIL() << "expected a cancellation error";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("cancelled"), std::string::npos) << e.what();
  }
}

TEST(DatasetInfo, JsonHasCountsAndBounds)
{
  auto d = ReaderRegistry::instance().read(data("cube-minimal.om"));
  DatasetInfo info = DatasetInfo::describe(d);
  const std::string json = info.toJson();
  EXPECT_NE(json.find("\"points\": 8"), std::string::npos) << json;
  EXPECT_NE(json.find("\"polys\": 12"), std::string::npos) << json;
  EXPECT_NE(info.toText().find("Points:     8"), std::string::npos);
}
