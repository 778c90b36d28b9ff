// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxSoftwareImageComparison.h"

#include "pxError.h"
#include "pxSoftwareFrame.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cstdlib>

namespace parallax
{
std::vector<int> SoftwareImageComparison::objectIds(const SoftwareFrame& frame)
{
  std::vector<int> out;
  out.reserve(frame.TriangleIds.size());
  const std::vector<std::size_t>& first = frame.MeshFirstTriangle;
  for (int id : frame.TriangleIds)
  {
    if (id < 0)
    {
      out.push_back(id);
      continue;
    }
    // The last mesh whose first triangle is <= id.
    const auto it = std::upper_bound(first.begin(), first.end(), static_cast<std::size_t>(id));
    out.push_back(static_cast<int>(it - first.begin()) - 1);
  }
  return out;
}

SoftwareImageComparison::Result SoftwareImageComparison::compare(vtkImageData* a,
  vtkImageData* b,
  const std::vector<int>& ids,
  int threshold,
  int edgeRadius)
{
  const int* da = a->GetDimensions();
  const int* db = b->GetDimensions();
  if (da[0] != db[0] || da[1] != db[1])
  {
    throw Error("image comparison", "the images differ in size");
  }
  vtkDataArray* sa = a->GetPointData()->GetScalars();
  vtkDataArray* sb = b->GetPointData()->GetScalars();
  if (!sa || !sb || sa->GetNumberOfComponents() < 3 || sb->GetNumberOfComponents() < 3)
  {
    throw Error("image comparison", "needs RGB images");
  }
  const int w = da[0], h = da[1];
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  if (!ids.empty() && ids.size() != n)
  {
    throw Error("image comparison", "the object ids do not match the image size");
  }
  // Edge pixels: a line/point, or a 4-neighbour with another object; then grown.
  std::vector<char> edge(n, 0), excluded(n, 0);
  if (!ids.empty())
  {
    for (int y = 0; y < h; ++y)
    {
      for (int x = 0; x < w; ++x)
      {
        const std::size_t i = static_cast<std::size_t>(y) * w + x;
        const int id = ids[i];
        edge[i] = id == -2 || (x + 1 < w && ids[i + 1] != id) || (x > 0 && ids[i - 1] != id) ||
                  (y + 1 < h && ids[i + w] != id) || (y > 0 && ids[i - w] != id);
      }
    }
    for (int y = 0; y < h; ++y)
    {
      for (int x = 0; x < w; ++x)
      {
        if (!edge[static_cast<std::size_t>(y) * w + x])
        {
          continue;
        }
        for (int yy = std::max(0, y - edgeRadius); yy <= std::min(h - 1, y + edgeRadius); ++yy)
        {
          for (int xx = std::max(0, x - edgeRadius); xx <= std::min(w - 1, x + edgeRadius); ++xx)
          {
            excluded[static_cast<std::size_t>(yy) * w + xx] = 1;
          }
        }
      }
    }
  }
  Result r;
  r.Pixels = n;
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    if (excluded[i])
    {
      ++r.Excluded;
      continue;
    }
    int worst = 0;
    for (int c = 0; c < 3; ++c)
    {
      const int va = static_cast<int>(sa->GetComponent(static_cast<vtkIdType>(i), c));
      const int vb = static_cast<int>(sb->GetComponent(static_cast<vtkIdType>(i), c));
      worst = std::max(worst, std::abs(va - vb));
    }
    ++r.Compared;
    sum += worst;
    r.MaxDifference = std::max(r.MaxDifference, worst);
    r.Differing += worst > threshold ? 1 : 0;
  }
  r.Fraction = r.Compared ? static_cast<double>(r.Differing) / r.Compared : 0.0;
  r.MeanDifference = r.Compared ? sum / r.Compared : 0.0;
  return r;
}
} // namespace parallax
