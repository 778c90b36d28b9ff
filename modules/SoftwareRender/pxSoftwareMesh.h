// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxSoftwareMesh_h
#define pxSoftwareMesh_h

#include "ParallaxSoftwareRenderModule.h"

#include "pxClipPlane.h"
#include "pxScene.h"
#include "pxShadingMaterial.h"
#include "pxTransform.h"

#include <vtkSmartPointer.h>

#include <optional>
#include <string>
#include <vector>

class vtkPolyData;

namespace parallax
{
/**
 * One drawable: a surface (as GeometryCache gives it: polygons, strips, lines, vertices;
 * point normals and 8-bit RGB(A) point scalars are used when present), its world transform
 * and its material. SoftwareRenderer::meshes() makes these from a Scene, with the coefficients
 * and clipping planes of the scene's shading section (ShadingSettings).
 */
struct PARALLAXSOFTWARERENDER_EXPORT SoftwareMesh
{
  vtkSmartPointer<vtkPolyData> Surface;
  Transform World;
  Material Look;
  std::string Name;
  /** ka, kd, ks, n and the highlight colour (unset ones from Look and VTK's defaults). */
  ShadingMaterial Shading;
  /** Enabled clipping planes for this mesh (world coordinates), with the scene's. */
  std::vector<ClipPlane> ClipPlanes;
  /** R.V or N.H for this mesh; unset: SoftwareOptions::Highlight. */
  std::optional<PhongReflection::Highlight> Highlight;
};
} // namespace parallax

#endif
