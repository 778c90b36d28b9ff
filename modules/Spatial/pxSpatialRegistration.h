// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxSpatialRegistration_h
#define pxSpatialRegistration_h

#include "ParallaxSpatialModule.h"

namespace parallax
{
/**
 * Add this module's filters to FilterRegistry::instance() ("parallax apply", the GUI's Filters
 * menu, scene files, Python's vtkPxRegistryFilter); the CLI runs this at start-up, the desktop
 * app when its Spatial part is installed; calling it again does nothing.
 *
 * - "octree": region octree leaf boxes of a closed surface, an image/volume (threshold) or a
 *   point cloud (occupancy), or the vtkHyperTreeGrid itself (output "tree");
 * - "point_lod": the level-of-detail points of a point cloud for one camera;
 * - "bsp_sort": the triangles in exact back-to-front order for one eye (BSP tree);
 * and the ".htg" reader (registerSpatialReaders) to ReaderRegistry::instance().
 */
PARALLAXSPATIAL_EXPORT void registerSpatialFilters();

class ReaderRegistry;
/**
 * Add the ".htg" reader (VTK's vtkXMLHyperTreeGridReader: the octrees `parallax octree` and the
 * "octree" filter write) to registry; registerSpatialFilters() adds it to the process-wide one.
 */
PARALLAXSPATIAL_EXPORT void registerSpatialReaders(ReaderRegistry& registry);
} // namespace parallax

#endif
