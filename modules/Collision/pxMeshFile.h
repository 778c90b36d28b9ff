// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxMeshFile_h
#define pxMeshFile_h

#include "ParallaxCollisionModule.h"
#include "pxTriangleMesh.h"

#include <string>

class vtkPolyData;

namespace parallax
{
/**
 * Read a triangle mesh for collision detection. `.off` and `.obj` are parsed here in double
 * precision (VTK's OBJ reader rounds to float, which would move the contact boundary); any
 * other format goes through ReaderRegistry::instance() and meshFromPolyData. Polygons with
 * more than three corners are fanned into triangles. The result is validated
 * (TriangleMesh::validate). Throws parallax::Error naming the file and the reason: missing,
 * unreadable, malformed (with the line), empty, NaN coordinates, bad indices.
 */
PARALLAXCOLLISION_EXPORT TriangleMesh readTriangleMesh(const std::string& path);

/** The polygons of a vtkPolyData (in double precision, triangle strips too) as a mesh. */
PARALLAXCOLLISION_EXPORT TriangleMesh meshFromPolyData(vtkPolyData* polyData);
} // namespace parallax

#endif
