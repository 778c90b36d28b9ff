// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxPolyDataWriter_h
#define pxPolyDataWriter_h

#include "ParallaxModelingModule.h"

#include <string>

class vtkPolyData;

namespace parallax
{
/**
 * Save a surface by the extension of path: .vtp (XML, binary appended), .vtk (legacy binary),
 * .stl (binary), .ply (binary, with normals) or .obj. The save is atomic (a failed write
 * never replaces an existing file); parallax::Error names the file and the reason.
 */
PARALLAXMODELING_EXPORT void writePolyData(const std::string& path, vtkPolyData* mesh);

/** The extensions writePolyData accepts, for messages: ".vtp, .vtk, .stl, .ply or .obj". */
PARALLAXMODELING_EXPORT std::string polyDataWriterExtensions();
} // namespace parallax

#endif
