// SPDX-License-Identifier: GPL-3.0-or-later
// Small helpers shared by the software renderer's tests.
#ifndef pxSoftwareTestSupport_h
#define pxSoftwareTestSupport_h

#include "pxPerspectiveProjection.h"
#include "pxProceduralSources.h"
#include "pxSoftwareCamera.h"
#include "pxSoftwareMesh.h"

#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <array>
#include <string>
#include <vector>

namespace parallax
{
namespace test
{
inline SoftwareMesh sphereMesh(double radius, int theta, int phi, const Transform& world = {})
{
  SoftwareMesh m;
  m.Surface = ProceduralSources::create("sphere",
    { { "radius", { radius } },
      { "theta_resolution", { double(theta) } },
      { "phi_resolution", { double(phi) } } });
  m.World = world;
  m.Name = "sphere";
  return m;
}

/** Camera at `eye` looking at `focal`, symmetric frustum. */
inline SoftwareCamera lookAtCamera(const Vec3& eye,
  const Vec3& focal,
  double viewAngle,
  int w,
  int h,
  double nearZ,
  double farZ,
  const Vec3& up = { 0, 1, 0 })
{
  SoftwareCamera c;
  c.View = PerspectiveProjection::lookAt(eye, focal, up);
  c.Projection = PerspectiveProjection::symmetric(viewAngle, double(w) / h, nearZ, farZ);
  c.Width = w;
  c.Height = h;
  return c;
}

inline std::array<int, 3> pixel(vtkImageData* image, int x, int y)
{
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  const int w = image->GetDimensions()[0];
  const unsigned char* p = rgb->GetPointer(3 * (static_cast<vtkIdType>(y) * w + x));
  return { p[0], p[1], p[2] };
}

inline const unsigned char* bytes(vtkImageData* image)
{
  return vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars())->GetPointer(0);
}

inline std::size_t byteCount(vtkImageData* image)
{
  const int* d = image->GetDimensions();
  return 3 * static_cast<std::size_t>(d[0]) * static_cast<std::size_t>(d[1]);
}

/** Pixels whose RGB differs from the colour `rgb`. */
inline std::size_t countNot(vtkImageData* image, const std::array<int, 3>& rgb)
{
  const unsigned char* p = bytes(image);
  std::size_t n = 0;
  for (std::size_t i = 0; i < byteCount(image); i += 3)
  {
    n += (p[i] != rgb[0] || p[i + 1] != rgb[1] || p[i + 2] != rgb[2]) ? 1 : 0;
  }
  return n;
}
} // namespace test
} // namespace parallax

#endif
