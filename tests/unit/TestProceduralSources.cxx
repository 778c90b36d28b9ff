// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxError.h"
#include "pxGeometryCache.h"
#include "pxProceduralSources.h"
#include "pxScene.h"

#include <vtkMassProperties.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkTriangleFilter.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace parallax;

namespace
{
double area(vtkPolyData* p)
{
  vtkNew<vtkTriangleFilter> tri;
  tri->SetInputData(p);
  vtkNew<vtkMassProperties> mass;
  mass->SetInputConnection(tri->GetOutputPort());
  mass->Update();
  return mass->GetSurfaceArea();
}
} // namespace

TEST(ProceduralSources, EverySourceMakesGeometryWithNormals)
{
  for (const auto& s : ProceduralSources::all())
  {
    auto poly = ProceduralSources::create(s.Name, {});
    ASSERT_NE(poly, nullptr) << s.Name;
    EXPECT_GT(poly->GetNumberOfPolys() + poly->GetNumberOfStrips(), 0) << s.Name;
    EXPECT_NE(poly->GetPointData()->GetNormals(), nullptr) << s.Name;
  }
}

TEST(ProceduralSources, AnalyticAreas)
{
  // Sphere of radius 2: 4 pi r^2 = 50.27; a 128x64 tessellation is within 0.2 %.
  auto sphere = ProceduralSources::create("sphere",
    { { "radius", { 2.0 } }, { "theta_resolution", { 128 } }, { "phi_resolution", { 64 } } });
  EXPECT_NEAR(area(sphere), 4 * M_PI * 4.0, 4 * M_PI * 4.0 * 2e-3);
  // Box 1 x 2 x 3: 2 (2 + 3 + 6) = 22 exactly.
  auto cube = ProceduralSources::create("cube", { { "size", { 1, 2, 3 } } });
  EXPECT_NEAR(area(cube), 22.0, 1e-9);
  // Torus R = 1, r = 0.25: 4 pi^2 R r = 9.87.
  auto torus = ProceduralSources::create("torus",
    { { "ring_radius", { 1.0 } },
      { "cross_section_radius", { 0.25 } },
      { "resolution", { 256, 128 } } });
  EXPECT_NEAR(area(torus), 4 * M_PI * M_PI * 0.25, 0.01);
}

TEST(ProceduralSources, Validation)
{
  EXPECT_NE(ProceduralSources::validate("sphere", { { "radius", { -1 } } }).find("at least 0"),
    std::string::npos);
  EXPECT_NE(ProceduralSources::validate("cube", { { "size", { 1, 2 } } }).find("expects 3 values"),
    std::string::npos);
  EXPECT_NE(ProceduralSources::validate("disk", { { "inner_radius", { 1 } } }).find("smaller"),
    std::string::npos);
  EXPECT_THROW(ProceduralSources::create("teapot", {}), Error);
  EXPECT_TRUE(ProceduralSources::validate("plane", { { "size", { 2, 3 } } }).empty());
}

TEST(GeometryCache, LoadsOnceAndReportsErrors)
{
  GeometryCache cache;
  const std::string path = std::string(PARALLAX_TEST_DATA_DIR) + "/cylinder.om";
  auto a = cache.file(path);
  auto b = cache.file(path);
  EXPECT_EQ(a.Get(), b.Get());
  EXPECT_TRUE(cache.contains(path));
  // Meshes without normals get them.
  EXPECT_NE(a->GetPointData()->GetNormals(), nullptr);
  EXPECT_THROW(cache.file("/no/such.ply"), Error);
  // Volumes become their outer surface.
  auto vol = cache.file(std::string(PARALLAX_TEST_DATA_DIR) + "/ironProt.vtk");
  EXPECT_GT(vol->GetNumberOfPolys(), 0);
}
