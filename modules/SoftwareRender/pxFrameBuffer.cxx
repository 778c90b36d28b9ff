// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxFrameBuffer.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>

namespace parallax
{
FrameBuffer::FrameBuffer(int width, int height, int depthBits, bool keepIds, bool cleared)
  : Width(width)
  , Height(height)
  , Depth(width, height, depthBits, cleared)
{
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  this->Color.reset(new float[3 * n]);
  if (cleared)
  {
    std::fill_n(this->Color.get(), 3 * n, 0.f);
  }
  if (keepIds)
  {
    this->Ids.assign(n, -1);
  }
}

void FrameBuffer::clearRows(const Color3& bottom, const Color3& top, int rowBegin, int rowEnd)
{
  rowBegin = std::max(rowBegin, 0);
  rowEnd = std::min(rowEnd, this->Height);
  for (int y = rowBegin; y < rowEnd; ++y)
  {
    const double t = (y + 0.5) / this->Height;
    float c[3];
    for (int k = 0; k < 3; ++k)
    {
      c[k] = static_cast<float>(bottom[k] + t * (top[k] - bottom[k]));
    }
    float* p = this->color(0, y);
    for (int x = 0; x < this->Width; ++x, p += 3)
    {
      p[0] = c[0];
      p[1] = c[1];
      p[2] = c[2];
    }
    if (!this->Ids.empty())
    {
      std::fill_n(&this->Ids[this->index(0, y)], this->Width, -1);
    }
  }
  this->Depth.clear(rowBegin, rowEnd);
}

vtkSmartPointer<vtkImageData> FrameBuffer::newImage() const
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(this->Width, this->Height, 1);
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetName("RGB");
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(static_cast<vtkIdType>(this->Width) * this->Height);
  image->GetPointData()->SetScalars(rgb);
  return image;
}

void FrameBuffer::writeRows(unsigned char* rgb, int rowBegin, int rowEnd) const
{
  rowBegin = std::max(rowBegin, 0);
  rowEnd = std::min(rowEnd, this->Height);
  if (rowBegin >= rowEnd)
  {
    return;
  }
  const std::size_t begin = 3 * this->index(0, rowBegin), end = 3 * this->index(0, rowEnd);
  for (std::size_t i = begin; i < end; ++i)
  {
    // Round half up, as lround does for these non-negative values.
    const float c = std::clamp(this->Color[i], 0.f, 1.f);
    rgb[i] = static_cast<unsigned char>(c * 255.f + 0.5f);
  }
}

vtkSmartPointer<vtkImageData> FrameBuffer::toImage() const
{
  vtkSmartPointer<vtkImageData> image = this->newImage();
  this->writeRows(
    vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars())->GetPointer(0),
    0,
    this->Height);
  return image;
}
} // namespace parallax
