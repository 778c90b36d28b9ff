// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxSceneFile_h
#define pxSceneFile_h

#include "ParallaxSceneModule.h"

#include <string>

namespace parallax
{
class Scene;

/**
 * The *.parallax.json scene format (docs/user/scene-format.md).
 *
 * Loading validates everything and throws parallax::Error whose subject is the file and
 * whose reason starts with the JSON pointer of the offending value ("/nodes/2/material/
 * opacity: must be between 0 and 1"). Saving is atomic: a failed save never overwrites the
 * old file.
 */
class PARALLAXSCENE_EXPORT SceneFile
{
public:
  static constexpr int FormatVersion = 1;
  static constexpr const char* Extension = ".parallax.json";

  /** True if path ends in .parallax.json. */
  static bool isSceneFile(const std::string& path);

  static Scene load(const std::string& path);
  /** Parse text; sourceName names it in errors, baseDir becomes Scene::BaseDir. */
  static Scene parse(const std::string& text,
    const std::string& sourceName,
    const std::string& baseDir);

  /** Serialise; file paths are written relative to the folder the scene is saved in. */
  static std::string serialize(const Scene& scene, const std::string& targetDir);
  static void save(const Scene& scene, const std::string& path);
};
} // namespace parallax

#endif
