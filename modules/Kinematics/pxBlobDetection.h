// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxBlobDetection_h
#define pxBlobDetection_h

#include "ParallaxKinematicsModule.h"

#include <string>
#include <vector>

namespace parallax
{
/** A grey-value image, row-major, pixel (x, y) at Pixels[y * Width + x]. */
struct GrayImage
{
  int Width = 0;
  int Height = 0;
  std::vector<float> Pixels;
};

/** A bright blob (marker image) with its sub-pixel centroid. */
struct Blob
{
  /** Intensity-weighted centroid, pixel centres at integer coordinates (OpenCV's). */
  double x = 0.0;
  double y = 0.0;
  /** Pixels above the threshold. */
  int Area = 0;
  /** Sum of (I - threshold) over the blob, the centroid's weight. */
  double Mass = 0.0;
  double Peak = 0.0;
};

struct BlobOptions
{
  /** Pixels brighter than this belong to blobs; negative: Otsu's threshold of the image. */
  double Threshold = -1.0;
  int MinArea = 3;
  int MaxArea = 5000;
};

/**
 * Bright-blob detection for retro-reflective markers: threshold, 8-connected components,
 * area limits, and the centroid sum (I - T) (x, y) / sum (I - T) over each component, which
 * is sub-pixel accurate for round spots. Blobs are returned sorted by y, then x.
 */
PARALLAXKINEMATICS_EXPORT std::vector<Blob> detectBlobs(const GrayImage& image,
  const BlobOptions& options = {});

/** Read an 8- or 16-bit image as grey values (OpenCV imgcodecs); throws parallax::Error. */
PARALLAXKINEMATICS_EXPORT GrayImage readGrayImage(const std::string& path);
} // namespace parallax

#endif
