// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxSceneShading_h
#define pxSceneShading_h

#include "ParallaxRenderingModule.h"

#include "pxShadingModel.h"

#include <array>
#include <vector>

class vtkActor;
class vtkRenderer;

namespace parallax
{
class Scene;
class SceneRenderer;
struct ClipPlane;
struct ShadingSettings;
struct SoftwareLight;

/*
 * The scene's shading section (ShadingSettings, docs/user/shading.md) on the GPU path, the
 * same values the software pipeline reads (SoftwareRenderer::meshes):
 * - lights: the renderer's lights replaced (none in the settings: left as they are, which is
 *   SceneRenderer's light kit);
 * - per object: ka, kd, ks, n and the highlight colour on the actor's vtkProperty; the
 *   highlight term (R.V or N.H) and the shading model by applyShadingModel; the scene's and
 *   the object's clipping planes on the mapper (vtkMapper clipping planes, world
 *   coordinates, at most 6).
 */

/** Replace renderer's lights by lights (directional: camera or scene lights; point: scene). */
PARALLAXRENDERING_EXPORT void applyLights(vtkRenderer* renderer,
  const std::vector<SoftwareLight>& lights);
/** Replace the mapper's clipping planes by the enabled ones of planes. */
PARALLAXRENDERING_EXPORT void applyClipPlanes(vtkActor* actor,
  const std::vector<ClipPlane>& planes);
/** ka, kd, ks, n and the highlight colour on the actor's property. */
PARALLAXRENDERING_EXPORT void applyReflection(vtkActor* actor,
  double ka,
  double kd,
  double ks,
  double n,
  const std::array<double, 3>& specularColor);
/**
 * Everything above for the actors SceneRenderer staged from scene, with model for every
 * object. Call after SceneRenderer::build/update (they reset the actors' properties).
 */
PARALLAXRENDERING_EXPORT void applySceneShading(vtkRenderer* renderer,
  const SceneRenderer& staged,
  const Scene& scene,
  const ShadingSettings& settings,
  ShadingModel model = ShadingModel::Phong);
} // namespace parallax

#endif
