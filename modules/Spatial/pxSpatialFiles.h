// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxSpatialFiles_h
#define pxSpatialFiles_h

#include "ParallaxSpatialModule.h"

#include <string>

class vtkDataObject;

namespace parallax
{
/**
 * Save a result of this module atomically (modules/Core/pxAtomicFile.h) in VTK's XML format
 * chosen by the data type: vtkHyperTreeGrid as .htg, vtkUnstructuredGrid as .vtu, vtkPolyData
 * as .vtp (binary, not appended: VTK 9.1's appended hyper tree grid writer corrupts the file
 * header). Throws parallax::Error naming path when the extension does not fit the data or
 * writing fails; an existing file is then left as it was.
 */
PARALLAXSPATIAL_EXPORT void writeSpatialResult(const std::string& path, vtkDataObject* data);
} // namespace parallax

#endif
