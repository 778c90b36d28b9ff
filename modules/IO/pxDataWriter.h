// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxDataWriter_h
#define pxDataWriter_h

#include "ParallaxIOModule.h"

#include <string>
#include <vector>

class vtkDataObject;

namespace parallax
{
/**
 * Writes data objects to the formats Parallax reads, chosen by extension: .vtp (XML PolyData),
 * .vtu (XML UnstructuredGrid), .vti (XML ImageData), .htg (XML HyperTreeGrid: octrees),
 * .vtk (legacy, any type), .stl, .ply, .obj (surfaces). Data of another type is converted where
 * that loses nothing a user would miss (a dataset's surface for .vtp/.stl/.ply/.obj, any dataset as
 * an unstructured grid for .vtu) and refused otherwise (.vti needs image data). Saves are atomic: a
 * failed write never destroys an existing file. Throws parallax::Error naming the file and the
 * reason.
 */
class PARALLAXIO_EXPORT DataWriter
{
public:
  static void write(vtkDataObject* data, const std::string& path);
  /** The extensions write() accepts (lower case, with the dot). */
  static std::vector<std::string> extensions();
};
} // namespace parallax

#endif
