// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxViewerSettings_h
#define pxViewerSettings_h

#include "pxDisplayConfiguration.h"
#include "pxHeadPose.h"
#include "pxStereoMode.h"

#include <string>

namespace parallax
{
class Scene;

namespace gui
{
/**
 * Everything the viewer-centred main view and the room view show: which display configuration
 * (and how the scene file refers to it), which of its screens the main view is, the stereo
 * mode, the eye parameters and the tracked head.
 *
 * The scene file stores only part of it (docs/user/scene-format.md): the "display" section
 * {"configuration": NAME-or-PATH-or-object, "stereo": MODE} and the "head_pose" section
 * {"position": [x, y, z], "yaw", "pitch", "roll"}. Screen, IPD, near and far are not in the
 * format; they start from the configuration's values.
 */
struct ViewerSettings
{
  /** How the configuration is referred to. */
  enum class Source
  {
    Bundled, // Reference is a bundled name ("monitor", "workbench", "cave4", "cave5")
    File,    // Reference is an absolute path
    Inline   // InlineJson is the configuration object itself (from a scene file)
  };
  Source From = Source::Bundled;
  std::string Reference = "monitor";
  std::string InlineJson;

  DisplayConfiguration Display;
  int ScreenIndex = 0;
  StereoMode Mode = StereoMode::Mono;
  double Ipd = 0.064;
  double Near = 0.05;
  double Far = 100.0;
  HeadPose Head;

  /** The bundled monitor with its defaults (a built-in monitor if the data is missing). */
  static ViewerSettings defaults();
  /** Load a configuration by reference; IPD, near and far become its values. Throws Error. */
  void loadConfiguration(Source from, const std::string& reference);
  /** 0.6 m in front of the first screen's centre (as `parallax render --display` does). */
  static HeadPose defaultHead(const DisplayConfiguration& display);
  const Screen& screen() const;

  /** The scene has a "display" section. */
  static bool sceneHasDisplay(const Scene& scene);
  /**
   * Read the scene's "display" and "head_pose" sections (validated by the library's
   * ViewerSetup; relative paths resolve against the scene's folder). sourceName names the
   * scene in errors. Throws parallax::Error.
   */
  static ViewerSettings fromScene(const Scene& scene, const std::string& sourceName);

  /** The "display" section as JSON text. */
  std::string displaySection() const;
  /** The "head_pose" section as JSON text. */
  std::string headSection() const;
  /**
   * A "display" section as it should be written into a scene saved in targetDir: a path to a
   * configuration file becomes relative to targetDir (it was relative to baseDir or absolute).
   * Anything else is returned unchanged.
   */
  static std::string relocateDisplaySection(const std::string& displayJson,
    const std::string& baseDir,
    const std::string& targetDir);

  /** The same configuration reference (not the values). */
  bool sameConfiguration(const ViewerSettings& other) const;
};
} // namespace gui
} // namespace parallax

#endif
