// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxBlobDetection.h"

#include "pxError.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace parallax
{
std::vector<Blob> detectBlobs(const GrayImage& image, const BlobOptions& options)
{
  const int w = image.Width;
  const int h = image.Height;
  if (w <= 0 || h <= 0 || image.Pixels.size() != static_cast<std::size_t>(w) * h)
  {
    throw Error("blob detection", "image size does not match its pixels");
  }
  double threshold = options.Threshold;
  if (threshold < 0.0)
  {
    cv::Mat m(h, w, CV_32F, const_cast<float*>(image.Pixels.data()));
    cv::Mat m8;
    double lo = 0.0;
    double hi = 0.0;
    cv::minMaxLoc(m, &lo, &hi);
    const double scale = hi > lo ? 255.0 / (hi - lo) : 1.0;
    m.convertTo(m8, CV_8U, scale, -lo * scale);
    cv::Mat dummy;
    const double t8 = cv::threshold(m8, dummy, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
    threshold = lo + t8 / scale;
  }
  std::vector<int> label(static_cast<std::size_t>(w) * h, 0);
  std::vector<Blob> blobs;
  std::vector<int> stack;
  int next = 0;
  for (int y0 = 0; y0 < h; ++y0)
  {
    for (int x0 = 0; x0 < w; ++x0)
    {
      const std::size_t i0 = static_cast<std::size_t>(y0) * w + x0;
      if (label[i0] != 0 || !(image.Pixels[i0] > threshold))
      {
        continue;
      }
      ++next;
      label[i0] = next;
      stack.assign(1, static_cast<int>(i0));
      Blob blob;
      double sx = 0.0;
      double sy = 0.0;
      while (!stack.empty())
      {
        const int i = stack.back();
        stack.pop_back();
        const int x = i % w;
        const int y = i / w;
        const double weight = image.Pixels[i] - threshold;
        sx += weight * x;
        sy += weight * y;
        blob.Mass += weight;
        blob.Peak = std::max(blob.Peak, static_cast<double>(image.Pixels[i]));
        ++blob.Area;
        for (int dy = -1; dy <= 1; ++dy)
        {
          for (int dx = -1; dx <= 1; ++dx)
          {
            const int nx = x + dx;
            const int ny = y + dy;
            if (nx < 0 || ny < 0 || nx >= w || ny >= h)
            {
              continue;
            }
            const std::size_t j = static_cast<std::size_t>(ny) * w + nx;
            if (label[j] == 0 && image.Pixels[j] > threshold)
            {
              label[j] = next;
              stack.push_back(static_cast<int>(j));
            }
          }
        }
      }
      if (blob.Area < options.MinArea || blob.Area > options.MaxArea || !(blob.Mass > 0.0))
      {
        continue;
      }
      blob.x = sx / blob.Mass;
      blob.y = sy / blob.Mass;
      blobs.push_back(blob);
    }
  }
  std::sort(blobs.begin(),
    blobs.end(),
    [](const Blob& a, const Blob& b) { return a.y < b.y || (a.y == b.y && a.x < b.x); });
  return blobs;
}

GrayImage readGrayImage(const std::string& path)
{
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
  {
    throw Error(path, "no such file");
  }
  cv::Mat m;
  try
  {
    m = cv::imread(path, cv::IMREAD_GRAYSCALE | cv::IMREAD_ANYDEPTH);
  }
  catch (const cv::Exception& e)
  {
    throw Error(path, "cannot read the image: " + e.err);
  }
  if (m.empty())
  {
    throw Error(path, "not an image OpenCV can read (or a truncated one)");
  }
  GrayImage image;
  image.Width = m.cols;
  image.Height = m.rows;
  cv::Mat f;
  m.convertTo(f, CV_32F);
  image.Pixels.assign(f.begin<float>(), f.end<float>());
  return image;
}
} // namespace parallax
