// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxDepthPrecision.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkFramebufferPass.h>
#include <vtkImageData.h>
#include <vtkMapper.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextureObject.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cmath>

namespace parallax
{
const char* depthFormatName(DepthFormat format)
{
  switch (format)
  {
    case DepthFormat::Fixed16:
      return "16";
    case DepthFormat::Fixed24:
      return "24";
    case DepthFormat::Fixed32:
      return "32";
    case DepthFormat::Float32:
      return "32f";
  }
  return "24";
}

bool parseDepthFormat(const std::string& text, DepthFormat& format)
{
  for (DepthFormat f :
    { DepthFormat::Fixed16, DepthFormat::Fixed24, DepthFormat::Fixed32, DepthFormat::Float32 })
  {
    if (text == depthFormatName(f))
    {
      format = f;
      return true;
    }
  }
  return false;
}

double depthResolution(DepthFormat format, double n, double f, double z)
{
  // d(z) = f/(f-n) (1 - n/z); dd/dz = f n / ((f-n) z^2), so dz = step(d) z^2 (f-n) / (f n).
  const double slope = z * z * (f - n) / (f * n);
  switch (format)
  {
    case DepthFormat::Fixed16:
      return slope / 65536.0;
    case DepthFormat::Fixed24:
      return slope / 16777216.0;
    case DepthFormat::Fixed32:
      return slope / 4294967296.0;
    case DepthFormat::Float32:
    {
      const double d = f / (f - n) * (1.0 - n / z);
      int exponent = 0;
      std::frexp(d, &exponent); // d = m 2^exponent, m in [0.5, 1)
      return slope * std::ldexp(1.0, exponent - 24);
    }
  }
  return slope;
}

DepthPrecisionExperiment::DepthPrecisionExperiment(vtkRenderWindow* window)
  : Window(window)
{
}

FightingSample DepthPrecisionExperiment::measure(double separation) const
{
  // Both drawing orders: with a LESS depth test a tie keeps the square drawn first, with
  // LEQUAL the one drawn last, so the back square shows in one of the two orders exactly when
  // the buffer cannot tell the squares apart (independent of the context's depth function).
  FightingSample s;
  s.Separation = separation;
  for (int order = 0; order < 2; ++order)
  {
    s.BackFraction = std::max(s.BackFraction, backFraction(this->image(separation, order == 1)));
  }
  return s;
}

vtkSmartPointer<vtkImageData> DepthPrecisionExperiment::image(double separation,
  bool backFirst) const
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0, 0, 0);
  const double half = 0.2 * this->Distance; // the squares fill about 40 % of the view
  const double colours[2][3] = { { 1, 0, 0 }, { 0, 0, 1 } }; // front red, back blue
  for (int i = 0; i < 2; ++i)
  {
    const int k = backFirst ? 1 - i : i;
    // Tilted by 10 degrees about x, so that the depth varies across the square and the
    // fraction of fighting pixels does not hinge on where one depth value falls between two
    // buffer levels.
    const double z = -(this->Distance + (k == 0 ? 0.0 : separation));
    const double tilt = half * std::tan(10.0 * 3.14159265358979323846 / 180.0);
    vtkNew<vtkPlaneSource> plane;
    plane->SetOrigin(-half, -half, z - tilt);
    plane->SetPoint1(half, -half, z - tilt);
    plane->SetPoint2(-half, half, z + tilt);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(plane->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->LightingOff();
    actor->GetProperty()->SetColor(colours[k][0], colours[k][1], colours[k][2]);
    renderer->AddActor(actor);
  }
  // No polygon offset: the experiment is about the depth buffer alone.
  const int resolve = vtkMapper::GetResolveCoincidentTopology();
  vtkMapper::SetResolveCoincidentTopologyToOff();
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0, 0, 0);
  camera->SetFocalPoint(0, 0, -1);
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(30.0);
  camera->SetClippingRange(this->Near, this->Far);
  if (this->ResetClippingRange)
  {
    renderer->ResetCameraClippingRange();
  }
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkFramebufferPass> framebuffer;
  framebuffer->SetDelegatePass(steps);
  const int formats[] = { vtkTextureObject::Fixed16,
    vtkTextureObject::Fixed24,
    vtkTextureObject::Fixed32,
    vtkTextureObject::Float32 };
  framebuffer->SetDepthFormat(formats[static_cast<int>(this->Format)]);
  renderer->SetPass(framebuffer);
  this->Window->AddRenderer(renderer);
  this->Window->Render();
  vtkMapper::SetResolveCoincidentTopology(resolve);
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(this->Window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  this->Window->RemoveRenderer(renderer);
  renderer->SetPass(nullptr);
  framebuffer->ReleaseGraphicsResources(this->Window);
  return image;
}

double DepthPrecisionExperiment::backFraction(vtkImageData* image)
{
  const auto* rgb = static_cast<const unsigned char*>(image->GetScalarPointer());
  long long front = 0, back = 0;
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    const unsigned char* p = rgb + 3 * i;
    front += p[0] > 128 && p[2] < 128 ? 1 : 0;
    back += p[2] > 128 && p[0] < 128 ? 1 : 0;
  }
  return front + back > 0 ? static_cast<double>(back) / static_cast<double>(front + back) : 0.0;
}

double DepthPrecisionExperiment::threshold() const
{
  const double analytic = depthResolution(this->Format, this->Near, this->Far, this->Distance);
  double lo = analytic * 1e-4; // fights (or is assumed to)
  double hi = analytic * 1e4;  // resolved
  if (this->measure(hi).BackFraction > 0.01)
  {
    return hi;
  }
  if (this->measure(lo).BackFraction <= 0.01)
  {
    return lo;
  }
  while (hi / lo > 1.05)
  {
    const double mid = std::sqrt(lo * hi);
    if (this->measure(mid).BackFraction <= 0.01)
    {
      hi = mid;
    }
    else
    {
      lo = mid;
    }
  }
  return hi;
}
} // namespace parallax
