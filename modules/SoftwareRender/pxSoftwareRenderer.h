// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxSoftwareRenderer_h
#define pxSoftwareRenderer_h

#include "ParallaxSoftwareRenderModule.h"

#include "pxGeometryCache.h"
#include "pxSoftwareCamera.h"
#include "pxSoftwareFrame.h"
#include "pxSoftwareMesh.h"
#include "pxSoftwareOptions.h"

#include <memory>
#include <string>
#include <vector>

namespace parallax
{
class Reporter;
class Scene;

/**
 * The seed's rendering pipeline (II.1) in software, without OpenGL:
 *
 *  1 transform   model -> world -> view -> clip, points as row vectors (SeedTransform)
 *  2 cull        backface elimination in view coordinates (BackfaceCuller)
 *  3 project     the camera's 4x4 projection into the canonical view volume
 *  4 clip        Sutherland-Hodgman in homogeneous clip space (PolygonClipper)
 *  5 scan        edge list, DDA, even-odd spans; Bresenham for lines (ScanConverter,
 *                BresenhamLine)
 *  6 hide        z-buffer of DepthBits bits, GL_LESS: the first of equal depths wins
 *                (DepthBuffer)
 *  7 shade       Phong's reflection model, flat / Gouraud / Phong / hybrid
 *                (PhongReflection, PolygonRasterizer)
 *
 * Stage 1 reads each surface's cells into flat arrays once (MeshTopology: polygons with more
 * than three corners triangulated, strips decomposed, edges, lines, points), kept in
 * MeshTopologyCache while the surface's MTime does not change, so that repeated frames skip
 * the serial cell traversal; then the vertices of all meshes, as one sequence split over the
 * threads, are transformed, lit (Gouraud) and projected. User clipping planes
 * (SoftwareOptions::ClipPlanes, SoftwareMesh::ClipPlanes) are a stage 4c after the view
 * volume. Stages 2-4 run per triangle, in chunks of 1024 triangles that the threads take as
 * they come free (each chunk's polygons in flat vertex pools, drawn chunk after chunk); stages
 * 5-7 run per thread
 * on the thread's horizontal bands of the image (seed IV.3, "Partition"). Every band sees
 * the same triangles in the same order, so the image does not depend on the number of
 * threads. Opaque polygons are drawn in scene order (depth-first node order, then
 * cell order), then lines and points, then translucent polygons sorted back to front and
 * blended without writing depth.
 *
 * Not done: textures, scalar colour mapping other than direct 8-bit RGB(A) and VTK's default
 * red-to-blue table, parallel projections, anti-aliasing, shadows.
 */
class PARALLAXSOFTWARERENDER_EXPORT SoftwareRenderer
{
public:
  /** With its own geometry cache. */
  SoftwareRenderer();
  /** With a shared cache (the one the GUI or CLI already filled). */
  explicit SoftwareRenderer(GeometryCache& cache, Reporter* reporter = nullptr);
  ~SoftwareRenderer();
  SoftwareRenderer(const SoftwareRenderer&) = delete;
  SoftwareRenderer& operator=(const SoftwareRenderer&) = delete;

  /**
   * Render the visible nodes of a scene with its shading section (ShadingSettings: per object
   * ka, kd, ks, n, highlight colour and clipping planes, the highlight term, and its lights,
   * which replace options.Lights unless options.SceneLights is off). Objects that fail to load
   * are listed in Errors.
   */
  SoftwareFrame render(const Scene& scene,
    const SoftwareCamera& camera,
    const SoftwareOptions& options = SoftwareOptions());
  /** Render a list of meshes. */
  static SoftwareFrame render(const std::vector<SoftwareMesh>& meshes,
    const SoftwareCamera& camera,
    const SoftwareOptions& options = SoftwareOptions());

  /** The visible nodes with objects, depth first, with their world transforms. */
  std::vector<SoftwareMesh> meshes(const Scene& scene, std::vector<std::string>* errors = nullptr);

  /**
   * The scene's camera for a width x height image, as the OpenGL view sets it up: its
   * CameraSpec (or, without one, the default view fitted to the bounds), the clipping range
   * from the bounds of the visible meshes as vtkRenderer::ResetCameraClippingRange computes
   * it, and the scene's background (gradient when it has one).
   */
  SoftwareCamera camera(const Scene& scene, int width, int height);
  /** The same from meshes (focal point etc. from spec). */
  static SoftwareCamera camera(const CameraSpec& spec,
    const std::vector<SoftwareMesh>& meshes,
    int width,
    int height);

private:
  std::unique_ptr<GeometryCache> OwnCache;
  GeometryCache* Cache;
  Reporter* Target;
};
} // namespace parallax

#endif
