// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxSoftwareMesh_h
#define pxSoftwareMesh_h

#include "ParallaxSoftwareRenderModule.h"

#include "pxScene.h"
#include "pxTransform.h"

#include <vtkSmartPointer.h>

#include <string>

class vtkPolyData;

namespace parallax
{
/**
 * One drawable: a surface (as GeometryCache gives it: polygons, strips, lines, vertices;
 * point normals and 8-bit RGB(A) point scalars are used when present), its world transform
 * and its material. SoftwareRenderer::meshes() makes these from a Scene.
 */
struct PARALLAXSOFTWARERENDER_EXPORT SoftwareMesh
{
  vtkSmartPointer<vtkPolyData> Surface;
  Transform World;
  Material Look;
  std::string Name;
};
} // namespace parallax

#endif
