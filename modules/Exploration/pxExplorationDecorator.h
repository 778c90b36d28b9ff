// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxExplorationDecorator_h
#define pxExplorationDecorator_h

#include "ParallaxExplorationModule.h"

#include <vtkSmartPointer.h>

class vtkDataObject;

namespace parallax
{
struct ObjectSpec;
class Scene;

/**
 * Make every SceneRenderer (the app's view, headless renders) show the nodes' "exploration"
 * sections (ExplorationSection): colouring, volume, slices. The object's data as read (for
 * volumes and slices) is kept for the last few objects, so edits do not read the file again.
 * A section that cannot be shown (unknown array, not image data) is the node's error.
 */
PARALLAXEXPLORATION_EXPORT void installExplorationDecorator();
/**
 * The object's data as read (a volume as image data), from the same small cache; the GUI's
 * panels probe and histogram it. Throws parallax::Error.
 */
PARALLAXEXPLORATION_EXPORT vtkSmartPointer<vtkDataObject> explorationData(const ObjectSpec& object,
  const Scene& scene);
/** Forget the kept data (tests; a file that changed on disk). */
PARALLAXEXPLORATION_EXPORT void clearExplorationDataCache();
} // namespace parallax

#endif
