// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxModelingRegistration_h
#define pxModelingRegistration_h

#include "ParallaxModelingModule.h"

namespace parallax
{
/**
 * Make this module's representations usable everywhere (the CLI runs this at start-up, the
 * desktop app when its Modeling part is installed; calling it again does nothing):
 *
 * - FilterRegistry ("parallax apply", Filters menu, scene files, Python's
 *   vtkPxRegistryFilter): "boolean" (the input OP a second solid: a primitive or a mesh file;
 *   the registry's filters have one input, so the second operand is a property) and
 *   "implicit_clip" (keep the part of any dataset inside or outside an implicit shape);
 * - ProceduralSources (scene "source" objects, saved as parameters): "teapot" (the Utah
 *   teapot's Bezier patches), "implicit_blend" (a sphere smoothly united with a torus),
 *   "rounded_box" (a box with rounded edges, as an implicit shape contoured);
 * - the scene's "csg" objects (ProceduralSources::addDescribed): a CsgTree evaluated on load,
 *   files relative to the scene's folder.
 */
PARALLAXMODELING_EXPORT void registerModelingExtensions();
} // namespace parallax

#endif
