// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxSoftwareFrame_h
#define pxSoftwareFrame_h

#include "ParallaxSoftwareRenderModule.h"

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <cstddef>
#include <string>
#include <vector>

namespace parallax
{
/** Counts and times of one SoftwareRenderer::render(). */
struct PARALLAXSOFTWARERENDER_EXPORT SoftwareStatistics
{
  /** Triangles that entered the pipeline (polygons with n > 3 corners count n - 2). */
  std::size_t TrianglesIn = 0;
  /** Removed by backface culling. */
  std::size_t Culled = 0;
  /** Entirely outside one plane of the view volume (trivially rejected by outcodes). */
  std::size_t Rejected = 0;
  /** Crossed the boundary of the view volume and were cut by Sutherland-Hodgman. */
  std::size_t Clipped = 0;
  /** Polygons handed to scan conversion (clipped ones included, empty ones not). */
  std::size_t Rasterized = 0;
  /** Line segments (edges, wireframe) drawn after clipping. */
  std::size_t Lines = 0;
  /** Fragments that passed the depth test and were written (summed over threads). */
  std::size_t PixelsWritten = 0;
  int Threads = 1;
  double GeometrySeconds = 0; // transform, cull, clip, project (stages 1-4)
  double RasterSeconds = 0;   // scan conversion, z-buffer, shading (stages 5-7)
  double TotalSeconds = 0;
  /** CPU time of all threads together (thread CPU clocks; independent of other load). */
  double CpuSeconds = 0;
  /**
   * CPU time along the critical path: the main thread's serial work plus, for each parallel
   * section, its longest part. On otherwise idle cores the wall time approaches this; the
   * 1-thread CpuSeconds over the n-thread CriticalCpuSeconds estimates the speed-up that a
   * loaded machine's wall clock cannot show.
   */
  double CriticalCpuSeconds = 0;
};

/** The result of SoftwareRenderer::render(). */
struct PARALLAXSOFTWARERENDER_EXPORT SoftwareFrame
{
  /** width x height x 1, 3-component unsigned char scalars "RGB", row 0 at the bottom. */
  vtkSmartPointer<vtkImageData> Image;
  SoftwareStatistics Stats;
  /** Objects that could not be loaded (the rest of the scene is still drawn). */
  std::vector<std::string> Errors;
  /**
   * With SoftwareOptions::TriangleIds: per pixel (row 0 at the bottom) the index of the
   * triangle that wrote it last (numbered as TrianglesIn counts: mesh by mesh, cell by cell),
   * -1 for background, -2 where a line or point was drawn over it. Translucent polygons do
   * not write ids.
   */
  std::vector<int> TriangleIds;
  /** Per mesh (in render order) the number of its first triangle in TriangleIds. */
  std::vector<std::size_t> MeshFirstTriangle;
};
} // namespace parallax

#endif
