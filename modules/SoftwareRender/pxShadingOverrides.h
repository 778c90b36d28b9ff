// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxShadingOverrides_h
#define pxShadingOverrides_h

#include "ParallaxSoftwareRenderModule.h"

#include "pxClipPlane.h"
#include "pxPhongReflection.h"
#include "pxShadingMaterial.h"
#include "pxSoftwareLight.h"

#include <optional>
#include <string>
#include <vector>

namespace parallax
{
class Scene;

/**
 * What `parallax render` can change about a scene's shading section (ShadingSettings):
 * `--specular phong|blinn`, `--ka --kd --ks --exponent` for every object, `--light` (replaces
 * the scene's lights; repeatable) and `--clip-plane nx,ny,nz,d` (added to the scene's planes;
 * repeatable). applyTo() writes them into a scene, so that both pipelines, which read the
 * section, render them.
 */
struct PARALLAXSOFTWARERENDER_EXPORT ShadingOverrides
{
  std::optional<PhongReflection::Highlight> Highlight;
  /** Set fields replace the objects' values (every node with an object). */
  ShadingMaterial Look;
  std::vector<SoftwareLight> Lights;
  std::vector<ClipPlane> ClipPlanes;

  bool empty() const { return !Highlight && Look.empty() && Lights.empty() && ClipPlanes.empty(); }
  /** Into scene's shading section; throws parallax::Error (a broken section, > 6 planes). */
  void applyTo(Scene& scene) const;

  /**
   * "directional:x,y,z" (towards the light, camera frame), "directional:x,y,z:world" or
   * "point:x,y,z" (scene coordinates), optionally followed by ":intensity"; throws
   * parallax::Error naming the option and the text.
   */
  static SoftwareLight parseLight(const std::string& text, const std::string& source = "--light");
};
} // namespace parallax

#endif
