// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxFrameBuffer_h
#define pxFrameBuffer_h

#include "ParallaxSoftwareRenderModule.h"

#include "pxDepthBuffer.h"
#include "pxPhongReflection.h"

#include <vtkSmartPointer.h>

#include <memory>
#include <vector>

class vtkImageData;

namespace parallax
{
/**
 * The render target: a linear RGB colour buffer (float, [0, 1] after clamping), the z-buffer
 * and optionally a triangle-id buffer, all width x height with row 0 at the bottom (VTK's
 * image order, OpenGL's window order). Threads write disjoint rows.
 */
class PARALLAXSOFTWARERENDER_EXPORT FrameBuffer
{
public:
  /**
   * cleared = false leaves colour and depth undefined until clearRows() (the renderer's
   * threads clear, and so first touch, their own rows); true clears to black and far.
   */
  FrameBuffer(int width, int height, int depthBits, bool keepIds = false, bool cleared = true);

  int width() const { return this->Width; }
  int height() const { return this->Height; }

  /**
   * Background for rows [rowBegin, rowEnd): bottom at the bottom row to top at the top row,
   * linear in the pixel centres' height (bottom == top: a plain colour); depth to far.
   */
  void clearRows(const Color3& bottom, const Color3& top, int rowBegin, int rowEnd);
  /** Clear the rows for which owns(y) is true. */
  template<typename Owns>
  void clearRows(const Color3& bottom, const Color3& top, Owns&& owns)
  {
    for (int y = 0; y < this->Height; ++y)
    {
      if (owns(y))
      {
        this->clearRows(bottom, top, y, y + 1);
      }
    }
  }

  float* color(int x, int y) { return &this->Color[3 * this->index(x, y)]; }
  const float* color(int x, int y) const { return &this->Color[3 * this->index(x, y)]; }
  DepthBuffer& depth() { return this->Depth; }
  const DepthBuffer& depth() const { return this->Depth; }
  bool keepsIds() const { return !this->Ids.empty(); }
  int& id(int x, int y) { return this->Ids[this->index(x, y)]; }
  const std::vector<int>& ids() const { return this->Ids; }

  /** 8-bit RGB, round(clamp(c, 0, 1) * 255), as vtkImageData (scalars named "RGB"). */
  vtkSmartPointer<vtkImageData> toImage() const;
  /** An image of the right size whose pixels writeRows() fills in. */
  vtkSmartPointer<vtkImageData> newImage() const;
  /** Convert rows [rowBegin, rowEnd) into rgb (3 bytes a pixel, width x height, row 0 first). */
  void writeRows(unsigned char* rgb, int rowBegin, int rowEnd) const;
  template<typename Owns>
  void writeRows(unsigned char* rgb, Owns&& owns) const
  {
    for (int y = 0; y < this->Height; ++y)
    {
      if (owns(y))
      {
        this->writeRows(rgb, y, y + 1);
      }
    }
  }

private:
  std::size_t index(int x, int y) const
  {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(this->Width) +
           static_cast<std::size_t>(x);
  }
  int Width;
  int Height;
  std::unique_ptr<float[]> Color;
  DepthBuffer Depth;
  std::vector<int> Ids;
};
} // namespace parallax

#endif
