// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxCollisionTestUtilities.h"
#include "pxError.h"
#include "pxMeshFile.h"

#include <gtest/gtest.h>

#include <fstream>

using namespace parallax;

namespace
{
std::string writeFile(const std::string& name, const std::string& content)
{
  const std::string path = std::string(PARALLAX_TEST_OUTPUT_DIR) + "/collision-" + name;
  std::ofstream(path) << content;
  return path;
}

std::string errorOf(const std::string& path)
{
  try
  {
    readTriangleMesh(path);
  }
  catch (const Error& e)
  {
    return e.what();
  }
  return "";
}
} // namespace

TEST(CollisionMeshFile, ReadsOffAndObjInDoublePrecision)
{
  const TriangleMesh tetra = readTriangleMesh(test::collisionData("tetra1.off"));
  ASSERT_EQ(tetra.Points.size(), 4U);
  ASSERT_EQ(tetra.Triangles.size(), 4U);
  EXPECT_EQ(tetra.Points[1][0], 0.65000000000000002); // not rounded to float
  EXPECT_EQ(tetra.Triangles[0], (std::array<int, 3>{ 2, 1, 0 }));
  const TriangleMesh env = readTriangleMesh(test::collisionData("env.obj"));
  EXPECT_EQ(env.Points.size(), 6540U); // PROVENANCE
  EXPECT_EQ(env.Triangles.size(), 2180U);
  const Aabb box = env.bounds();
  // Bounds computed independently with numpy from the file (PROVENANCE.md's bbox line says
  // x in [-3004.5, 3004.5] and z up to 987.5, which the file does not bear out).
  EXPECT_EQ(box.Min[0], -3004.5);
  EXPECT_EQ(box.Max[0], 2987.5);
  EXPECT_EQ(box.Min[1], -3004.5);
  EXPECT_EQ(box.Max[1], 3004.5);
  EXPECT_EQ(box.Min[2], -14.5);
  EXPECT_EQ(box.Max[2], 2987.5);
  const TriangleMesh quad = readTriangleMesh(
    writeFile("quad.obj", "# quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1/1 2/2 3/3 -1\n"));
  EXPECT_EQ(quad.Triangles.size(), 2U);
  EXPECT_EQ(quad.Triangles[1], (std::array<int, 3>{ 0, 2, 3 }));
}

TEST(CollisionMeshFile, BadFilesNameTheFileAndTheReason)
{
  EXPECT_EQ(errorOf("/no/such/mesh.off"), "/no/such/mesh.off: no such file");
  const std::string nan = writeFile("nan.off", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(errorOf(nan), nan + ": point 1 has a NaN or infinite coordinate");
  const std::string truncated = writeFile("short.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n");
  EXPECT_NE(errorOf(truncated).find("truncated"), std::string::npos);
  const std::string index = writeFile("index.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\n");
  EXPECT_EQ(errorOf(index), index + ": line 3: face index 3 out of range");
  const std::string empty = writeFile("empty.obj", "# nothing\n");
  EXPECT_EQ(errorOf(empty), empty + ": the mesh has no triangles");
  const std::string garbage = writeFile("garbage.off", "OFF\n3 1 0\n0 0 zero\n");
  EXPECT_EQ(errorOf(garbage), garbage + ": line 3: expected three coordinates");
  const std::string header = writeFile("header.off", "PLY\n");
  EXPECT_NE(errorOf(header).find("expected the OFF header"), std::string::npos);
}
