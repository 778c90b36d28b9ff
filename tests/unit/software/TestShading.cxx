// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 7: Phong's reflection model (seed III.1) and flat / Gouraud / Phong shading (III.2).
#include "pxPhongReflection.h"
#include "pxSoftwareRenderer.h"
#include "pxSoftwareTestSupport.h"

#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace parallax;

namespace
{
const double Pi = 3.14159265358979323846;

PhongReflection oneLight(const Vec3& towardsLight, PhongReflection::Highlight h)
{
  return PhongReflection({ SoftwareLight::directional(towardsLight, SoftwareLight::Frame::Camera) },
    Transform(),
    { 1, 1, 1 },
    h,
    false);
}
} // namespace

TEST(PhongReflection, AmbientDiffuseAndSpecularTermsAnalytically)
{
  PhongReflection::Coefficients k;
  k.Ka = 0.1;
  k.Kd = 0.6;
  k.Ks = 0.3;
  k.N = 10;
  const Color3 c{ 0.5, 1.0, 0.25 };
  // Light and viewer along the normal: I = ka C + kd C + ks.
  const Color3 i0 = oneLight({ 0, 0, 1 }, PhongReflection::Highlight::ReflectionVector)
                      .shade({ 0, 0, -5 }, { 0, 0, 1 }, k, c);
  for (int ch = 0; ch < 3; ++ch)
  {
    EXPECT_NEAR(i0[ch], 0.1 * c[ch] + 0.6 * c[ch] + 0.3, 1e-12);
  }
  // Light 60 degrees off the normal, viewer on the normal: L . N = 1/2, R . V = cos 60 and
  // N . H = cos 30.
  const Vec3 l{ std::sin(Pi / 3), 0, std::cos(Pi / 3) };
  const Color3 r = oneLight(l, PhongReflection::Highlight::ReflectionVector)
                     .shade({ 0, 0, -5 }, { 0, 0, 1 }, k, c);
  const Color3 h =
    oneLight(l, PhongReflection::Highlight::HalfVector).shade({ 0, 0, -5 }, { 0, 0, 1 }, k, c);
  EXPECT_NEAR(r[1], 0.1 + 0.6 * 0.5 + 0.3 * std::pow(0.5, 10), 1e-12);
  EXPECT_NEAR(h[1], 0.1 + 0.6 * 0.5 + 0.3 * std::pow(std::cos(Pi / 6), 10), 1e-12);
  // Light behind the surface: ambient only, no highlight.
  const Color3 b = oneLight({ 0, 0, -1 }, PhongReflection::Highlight::ReflectionVector)
                     .shade({ 0, 0, -5 }, { 0, 0, 1 }, k, c);
  EXPECT_NEAR(b[1], 0.1, 1e-12);
}

TEST(PhongReflection, PointLightsAndWorldLightsAreCarriedIntoViewCoordinates)
{
  PhongReflection::Coefficients k; // kd = 1, no specular
  // A world light above (+y), a view that turns world +y into view +z (rotation about x).
  const Transform view = Transform::rotation(90, { 1, 0, 0 });
  const PhongReflection world(
    { SoftwareLight::directional({ 0, 1, 0 }, SoftwareLight::Frame::World) },
    view,
    { 0, 0, 0 },
    PhongReflection::Highlight::ReflectionVector,
    true);
  EXPECT_NEAR(world.shade({ 0, 0, -1 }, { 0, 0, 1 }, k, { 1, 1, 1 })[0], 1.0, 1e-12);
  // A point light at (0, 0, 0) over a surface point at (0, 1, -1) with normal +z: L . N =
  // cos 45 degrees.
  const PhongReflection point({ SoftwareLight::point({ 0, 0, 0 }, SoftwareLight::Frame::Camera) },
    Transform(),
    { 0, 0, 0 },
    PhongReflection::Highlight::ReflectionVector,
    true);
  EXPECT_NEAR(point.shade({ 0, 1, -1 }, { 0, 0, 1 }, k, { 1, 1, 1 })[0], std::sqrt(0.5), 1e-12);
}

namespace
{
/** A coarse sphere (8 x 6) seen along a direction through the middle of a face. */
struct CoarseSphere
{
  SoftwareMesh Mesh;
  SoftwareCamera Camera;
  Vec3 ViewDir; // unit, from the centre towards the eye (world)
  SoftwareOptions Options;

  CoarseSphere()
  {
    Mesh = test::sphereMesh(1.0, 8, 6);
    Mesh.Look.Color = { 0.4, 0.4, 0.4 };
    Mesh.Look.Specular = 0.5;
    Mesh.Look.SpecularPower = 40;
    Mesh.Shading.SpecularColor = Color3{ 1, 1, 1 }; // the seed's highlight in the light's colour
    // theta = 22.5 degrees (between meridians 0 and 45), phi = 75 degrees from the +z pole
    // (between the rings at 60 and 90 degrees).
    const double th = 22.5 * Pi / 180, ph = 75 * Pi / 180;
    ViewDir = { std::sin(ph) * std::cos(th), std::sin(ph) * std::sin(th), std::cos(ph) };
    const double d = 6;
    Camera = test::lookAtCamera({ d * ViewDir[0], d * ViewDir[1], d * ViewDir[2] },
      { 0, 0, 0 },
      22,
      400,
      400,
      3,
      9,
      { 0, 0, 1 });
    Options.Lights = { SoftwareLight::headlight(1.0) };
    Options.LocalViewer = false; // viewer at infinity: the peak is where N = V exactly
  }

  /** Brightest vertex under the same lighting (what Gouraud can reach at most), and the
   * largest specular term at any vertex. */
  double brightestVertex(double* specular = nullptr) const
  {
    vtkDataArray* normals = Mesh.Surface->GetPointData()->GetNormals();
    double best = 0;
    for (vtkIdType i = 0; i < normals->GetNumberOfTuples(); ++i)
    {
      double n[3];
      normals->GetTuple(i, n);
      const double c = n[0] * ViewDir[0] + n[1] * ViewDir[1] + n[2] * ViewDir[2];
      if (c > 0)
      {
        // Headlight: L = V, R . V = 2 (N . V)^2 - 1.
        const double rv = std::max(0.0, 2 * c * c - 1);
        best = std::max(best, 0.4 * c + 0.5 * std::pow(rv, 40));
        if (specular)
        {
          *specular = std::max(*specular, 0.5 * std::pow(rv, 40));
        }
      }
    }
    return best;
  }
};

int maxChannel(vtkImageData* image, int* where = nullptr)
{
  const unsigned char* p = test::bytes(image);
  int best = 0;
  for (std::size_t i = 0; i < test::byteCount(image); i += 3)
  {
    if (p[i] > best)
    {
      best = p[i];
      if (where)
      {
        *where = int(i / 3);
      }
    }
  }
  return best;
}
} // namespace

TEST(Shading, GouraudMissesTheHighlightInsideAPolygonAndPhongFindsIt)
{
  CoarseSphere s;
  // The highlight peak is kd C + ks = 0.4 + 0.5 = 0.9 where the normal points at the viewer,
  // i.e. in the middle of a face. The nearest vertex normal is over 20 degrees away, where
  // the mirror term (R . V)^40 = cos(2 x 20 deg)^40 is below 1e-4: no vertex sees the
  // highlight, and the brightest is below the diffuse maximum kd C = 0.4.
  double vertexSpecular = 0;
  const double vertexPeak = s.brightestVertex(&vertexSpecular);
  EXPECT_LT(vertexSpecular, 1e-4);
  EXPECT_LT(vertexPeak, 0.4);

  s.Options.Shading = ShadingModel::Gouraud;
  const SoftwareFrame g = SoftwareRenderer::render({ s.Mesh }, s.Camera, s.Options);
  s.Options.Shading = ShadingModel::Phong;
  int at = -1;
  const SoftwareFrame p = SoftwareRenderer::render({ s.Mesh }, s.Camera, s.Options);
  const int gouraudMax = maxChannel(g.Image);
  const int phongMax = maxChannel(p.Image, &at);
  // Gouraud interpolates corner intensities: nothing brighter than the brightest corner.
  EXPECT_LE(gouraudMax, std::lround(vertexPeak * 255) + 1);
  // Phong reaches the peak (within 3 % for sampling on the pixel grid).
  EXPECT_GE(phongMax, std::lround(0.9 * 0.97 * 255));
  EXPECT_LE(phongMax, std::lround(0.9 * 255) + 1);

  // And the peak lies inside a polygon, well away from every projected vertex.
  const int px = at % 400, py = at / 400;
  const Transform vp = s.Camera.Projection * s.Camera.View;
  double nearest = 1e9;
  for (vtkIdType i = 0; i < s.Mesh.Surface->GetNumberOfPoints(); ++i)
  {
    double q[3];
    s.Mesh.Surface->GetPoint(i, q);
    const Vec3 ndc = vp.applyPoint({ q[0], q[1], q[2] });
    const double wx = (ndc[0] + 1) * 200, wy = (ndc[1] + 1) * 200;
    nearest = std::min(nearest, std::hypot(wx - (px + 0.5), wy - (py + 0.5)));
  }
  EXPECT_GT(nearest, 20.0);
}

TEST(Shading, FlatGivesOneColourPerTriangle)
{
  CoarseSphere s;
  s.Options.Shading = ShadingModel::Flat;
  s.Options.TriangleIds = true;
  const SoftwareFrame f = SoftwareRenderer::render({ s.Mesh }, s.Camera, s.Options);
  std::map<int, std::array<int, 3>> colour;
  std::size_t mismatches = 0, covered = 0;
  for (int y = 0; y < 400; ++y)
  {
    for (int x = 0; x < 400; ++x)
    {
      const int id = f.TriangleIds[std::size_t(y) * 400 + x];
      if (id < 0)
      {
        continue;
      }
      ++covered;
      const auto c = test::pixel(f.Image, x, y);
      auto it = colour.emplace(id, c).first;
      mismatches += it->second != c ? 1 : 0;
    }
  }
  EXPECT_GT(covered, 10000u);
  EXPECT_EQ(mismatches, 0u);
  // Every visible triangle (not culled) shows; a few edge-on ones at the rim may hit no pixel.
  EXPECT_LE(colour.size(), f.Stats.TrianglesIn - f.Stats.Culled);
  EXPECT_GE(colour.size(), (f.Stats.TrianglesIn - f.Stats.Culled) * 8 / 10);

  // Gouraud over the same triangles is not constant per triangle.
  s.Options.Shading = ShadingModel::Gouraud;
  const SoftwareFrame g = SoftwareRenderer::render({ s.Mesh }, s.Camera, s.Options);
  std::map<int, std::array<int, 3>> first;
  std::size_t varying = 0;
  for (int i = 0; i < 400 * 400; ++i)
  {
    const int id = g.TriangleIds[std::size_t(i)];
    if (id >= 0)
    {
      const auto c = test::pixel(g.Image, i % 400, i / 400);
      varying += first.emplace(id, c).first->second != c ? 1 : 0;
    }
  }
  EXPECT_GT(varying, covered / 2);
}

TEST(Shading, HybridIsCloseToPhong)
{
  CoarseSphere s;
  s.Options.Shading = ShadingModel::Phong;
  const SoftwareFrame p = SoftwareRenderer::render({ s.Mesh }, s.Camera, s.Options);
  s.Options.Shading = ShadingModel::Hybrid;
  const SoftwareFrame h = SoftwareRenderer::render({ s.Mesh }, s.Camera, s.Options);
  const unsigned char* a = test::bytes(p.Image);
  const unsigned char* b = test::bytes(h.Image);
  int worst = 0;
  std::size_t same = 0;
  for (std::size_t i = 0; i < test::byteCount(p.Image); ++i)
  {
    worst = std::max(worst, std::abs(int(a[i]) - int(b[i])));
    same += a[i] == b[i] ? 1 : 0;
  }
  EXPECT_LE(worst, 3);                               // mean of neighbours vs exact: tiny
  EXPECT_GT(same, test::byteCount(p.Image) * 3 / 4); // even pixels are identical
  EXPECT_EQ(p.Stats.PixelsWritten, h.Stats.PixelsWritten);
}
