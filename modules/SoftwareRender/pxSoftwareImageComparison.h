// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxSoftwareImageComparison_h
#define pxSoftwareImageComparison_h

#include "ParallaxSoftwareRenderModule.h"

#include <cstddef>
#include <vector>

class vtkImageData;

namespace parallax
{
struct SoftwareFrame;

/**
 * How far a software image is from a reference (the OpenGL view of the same scene and
 * camera). Two rasterisers never agree on the pixels an edge covers (coverage rules,
 * sub-pixel precision, line rasterisation), so a pixel-exact comparison says nothing; what
 * is worth knowing is whether the SURFACES agree: the recommended metric is the fraction of
 * the pixels away from object edges whose colour differs by more than a threshold in any
 * channel.
 *
 * Object edges come from the software frame (SoftwareOptions::TriangleIds): the boundaries
 * between different meshes and background, and every pixel a line or point was drawn on,
 * grown by edgeRadius pixels. Pixels that lie within it are not compared.
 */
class PARALLAXSOFTWARERENDER_EXPORT SoftwareImageComparison
{
public:
  struct Result
  {
    std::size_t Pixels = 0;      // all pixels
    std::size_t Excluded = 0;    // near an object edge or a line
    std::size_t Compared = 0;    // Pixels - Excluded
    std::size_t Differing = 0;   // compared pixels with some channel off by > threshold
    double Fraction = 0.0;       // Differing / Compared
    double MeanDifference = 0.0; // mean over compared pixels of the largest channel difference
    int MaxDifference = 0;
  };

  /**
   * Per pixel, the index of the mesh that covers it (-1 background, -2 line or point), from
   * a frame rendered with TriangleIds on. Empty if it was off.
   */
  static std::vector<int> objectIds(const SoftwareFrame& frame);

  /**
   * Compare two 8-bit RGB images of the same size. objectIds (from objectIds(); may be empty,
   * then nothing is excluded) marks the edges to leave out.
   */
  static Result compare(vtkImageData* image,
    vtkImageData* reference,
    const std::vector<int>& objectIds,
    int threshold = 16,
    int edgeRadius = 1);
};
} // namespace parallax

#endif
