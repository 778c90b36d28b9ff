// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxSoftwareOptions_h
#define pxSoftwareOptions_h

#include "ParallaxSoftwareRenderModule.h"

#include "pxClipPlane.h"
#include "pxPhongReflection.h"
#include "pxShadingModel.h"
#include "pxSoftwareLight.h"

#include <string>
#include <vector>

namespace parallax
{
// Stage 7b, how the reflection model is applied to a polygon: ShadingModel (Core).

/** Everything SoftwareRenderer::render() can be told besides the scene and the camera. */
struct PARALLAXSOFTWARERENDER_EXPORT SoftwareOptions
{
  ShadingModel Shading = ShadingModel::Phong;
  /** Backface elimination (II.3). Off: back faces are drawn, lit from behind if TwoSided. */
  bool BackfaceCulling = true;
  /** z-buffer word length, 1..32 (16, 24, 32 usual). */
  int DepthBits = 24;
  /** Threads for the geometry and raster stages; 0 = std::thread::hardware_concurrency(). */
  int Threads = 1;
  /**
   * Image partition (seed IV.3, "Partition"): the image is cut into horizontal bands of
   * BandRows rows that are dealt to the threads in turn (band b to thread b mod Threads),
   * which balances scenes whose geometry sits in part of the image. 0: one contiguous band
   * per thread (height / Threads rows each).
   */
  int BandRows = 16;
  /**
   * With several threads and BandRows > 0: every polygon is listed in the bands it touches
   * and the threads take the bands one at a time as they come free, each band cleared, drawn
   * and converted while it is in the cache (false: thread t draws the bands b with
   * b mod Threads == t straight into the whole frame buffer, the scheme before binning).
   */
  bool BinnedBands = true;
  /**
   * Default: VTK's light kit, as SceneRenderer uses for the OpenGL view. SoftwareRenderer::
   * render(const Scene&, ...) replaces them by the scene shading section's lights when it has
   * any and SceneLights is on (as applySceneShading does on the GPU path).
   */
  std::vector<SoftwareLight> Lights = SoftwareLight::lightKit();
  /** Rendering a Scene: its shading section's lights replace Lights (when it has any). */
  bool SceneLights = true;
  Color3 AmbientLight{ 1, 1, 1 };
  PhongReflection::Highlight Highlight = PhongReflection::Highlight::ReflectionVector;
  /** false: the viewer at infinity (V = +z in view coordinates), the seed's simplification. */
  bool LocalViewer = true;
  /** Interpolate attributes perspective-correctly (a/w, 1/w); false: linear in the window. */
  bool PerspectiveCorrect = true;
  /** Back faces (drawn when culling is off) use the negated normal, as VTK does. */
  bool TwoSidedLighting = true;
  /** Draw edges (surface_with_edges), wireframe and points styles with lines/points. */
  bool Lines = true;
  /**
   * Edges of surface_with_edges lie exactly on their own surface and would tie with it (or
   * lose by rounding). Each edge is pulled towards the eye along its projectors by this
   * fraction of its distance: it projects to the same pixels and wins the depth test where it
   * lies on the surface; surfaces more than this fraction of the distance in front still hide
   * it. (A depth offset in window units would not do: window depth is far from linear.)
   */
  double EdgeDepthBias = 2e-3;
  /**
   * Backface culling assumes opaque closed objects: the back half of a see-through object
   * is visible. false (the default): translucent polygons are never culled, as in VTK.
   */
  bool CullTranslucent = false;
  /**
   * User clipping planes in world coordinates for every mesh (up to 6 with the meshes' own;
   * see ClipPlane), clipped in homogeneous clip space after the view volume.
   */
  std::vector<ClipPlane> ClipPlanes;
  /** Keep, per pixel, the index of the triangle that wrote it (SoftwareFrame::TriangleIds). */
  bool TriangleIds = false;
  /**
   * Take each surface's triangles, edges, lines and points from MeshTopologyCache (built once
   * per surface and MTime) instead of traversing its cells every frame. The image is the same.
   */
  bool CacheTopology = true;
};
} // namespace parallax

#endif
