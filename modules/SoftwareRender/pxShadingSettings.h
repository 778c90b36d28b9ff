// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxShadingSettings_h
#define pxShadingSettings_h

#include "ParallaxSoftwareRenderModule.h"

#include "pxClipPlane.h"
#include "pxPhongReflection.h"
#include "pxShadingMaterial.h"
#include "pxSoftwareLight.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace parallax
{
class Scene;
struct SoftwareOptions;

/**
 * The shading part of a scene (docs/user/shading.md), shared by the GPU path and the software
 * pipeline: the highlight term (R.V or N.H), the lights (at infinity or point lights), clipping
 * planes for the whole scene, and per object (by node name) the reflection coefficients and
 * more clipping planes.
 *
 * It is stored in the scene file's reserved top-level section "extensions", under "shading"
 * (other keys of "extensions" are kept):
 *
 *   "extensions": { "shading": {
 *     "specular": "blinn",
 *     "lights": [ { "type": "directional", "direction": [1, 1, 1], "frame": "camera",
 *                   "color": [1, 1, 1], "intensity": 1 },
 *                 { "type": "point", "position": [0, 2, 0], "intensity": 0.5 } ],
 *     "clip_planes": [ { "normal": [0, 0, 1], "d": 0, "enabled": true } ],
 *     "objects": { "ball": { "material": { "ambient": 0.1, "diffuse": 0.7, "specular": 0.6,
 *                                          "specular_power": 40, "specular_color": [1, 1, 1] },
 *                            "clip_planes": [ ... ] } } } }
 *
 * No lights: VTK's light kit (what every view uses otherwise). Point lights are world lights
 * (a position in scene coordinates). Errors name the file and the JSON pointer.
 */
struct PARALLAXSOFTWARERENDER_EXPORT ShadingSettings
{
  static constexpr int MaxClipPlanes = 6; // OpenGL's guaranteed minimum, VTK's limit
  static constexpr int MaxLights = 8;     // the GPU shaders' light slots

  struct Object
  {
    ShadingMaterial Look;
    std::vector<ClipPlane> ClipPlanes;
    bool operator==(const Object& o) const { return Look == o.Look && ClipPlanes == o.ClipPlanes; }
    bool empty() const { return Look.empty() && ClipPlanes.empty(); }
  };

  /** R.V (Phong) or N.H (Blinn); unset: R.V. */
  std::optional<PhongReflection::Highlight> Highlight;
  /** Empty: VTK's light kit. */
  std::vector<SoftwareLight> Lights;
  std::vector<ClipPlane> ClipPlanes;
  std::map<std::string, Object> Objects;

  bool empty() const
  {
    return !Highlight && Lights.empty() && ClipPlanes.empty() && Objects.empty();
  }
  bool operator==(const ShadingSettings& o) const;
  bool operator!=(const ShadingSettings& o) const { return !(*this == o); }

  /** The object entry for a node name, or nullptr. */
  const Object* object(const std::string& name) const;
  /** The enabled planes that clip the node: the scene's, then the object's. */
  std::vector<ClipPlane> planesFor(const std::string& name) const;
  PhongReflection::Highlight highlight() const
  {
    return Highlight.value_or(PhongReflection::Highlight::ReflectionVector);
  }

  /** Highlight and lights into software options (lights only when there are any). */
  void applyTo(SoftwareOptions& options) const;

  /** The scene's settings (empty without a section); throws parallax::Error. */
  static ShadingSettings fromScene(const Scene& scene, const std::string& source = "scene");
  /** The "shading" object; throws parallax::Error naming source and the JSON pointer. */
  static ShadingSettings fromJson(const std::string& text, const std::string& source);
  /** The "shading" object as JSON text. */
  std::string toJson() const;
  /**
   * The scene's "extensions" section with "shading" replaced by these settings (removed when
   * empty); std::nullopt when nothing else is left in it. For undoable edits.
   */
  std::optional<std::string> extensionsSection(const Scene& scene) const;
  /** Store into the scene (Scene::Extensions["extensions"]). */
  void store(Scene& scene) const;

  /** "phong" (R.V) or "blinn" (N.H); false for anything else. */
  static bool parseHighlight(const std::string& text, PhongReflection::Highlight& out);
  static const char* highlightName(PhongReflection::Highlight h);
};
} // namespace parallax

#endif
