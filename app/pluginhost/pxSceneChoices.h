// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxSceneChoices_h
#define pxSceneChoices_h

#include <optional>
#include <string>

namespace parallax
{
class Scene;

/**
 * What a scene file remembers of the registries' choices (plugins/#9): the render pass and
 * the head tracker, two optional strings of the scene's reserved "extensions" section (other
 * keys of that section are kept):
 *
 *   "extensions": { "render_pass": "sobel", "tracker": "opentrack:4242?invert=yaw" }
 *
 * `parallax render` uses the scene's pass unless --pass says otherwise; the desktop app
 * applies both when it opens the scene and writes them back when they change.
 */
class SceneChoices
{
public:
  /** The remembered render pass ("" = none). Throws parallax::Error when it is no string. */
  static std::string renderPass(const Scene& scene);
  /** The remembered tracker spec ("" = none); throws like renderPass. */
  static std::string tracker(const Scene& scene);

  /**
   * The scene's "extensions" section (JSON text) with `key` set to value (removed when value
   * is empty); std::nullopt when nothing is left. For ExtensionEditCommand.
   */
  static std::optional<std::string> withEntry(const Scene& scene,
    const std::string& key,
    const std::string& value);
  /** Set (or, with "", remove) an entry in place. */
  static void set(Scene& scene, const std::string& key, const std::string& value);

  static constexpr const char* RenderPassKey = "render_pass";
  static constexpr const char* TrackerKey = "tracker";
};
} // namespace parallax

#endif
