// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxViewerSetup_h
#define pxViewerSetup_h

#include "ParallaxDisplayModule.h"

#include "pxDisplayConfiguration.h"
#include "pxHeadPose.h"

#include <string>

namespace parallax
{
/**
 * The viewer-centred set-up a scene file stores: its "display" section
 * {"configuration": NAME-or-PATH-or-inline-object, "stereo": MODE, "screen": NAME,
 * "ipd": m, "near": m, "far": m} (all but configuration optional) and its "head_pose"
 * section {"position": [x, y, z], "yaw": deg, "pitch": deg, "roll": deg}.
 */
struct PARALLAXDISPLAY_EXPORT ViewerSetup
{
  DisplayConfiguration Display;
  HeadPose Head;
  bool HasHead = false;
  std::string Stereo;     // "" = the configuration's own default
  std::string ScreenName; // the screen the desktop view shows ("" = the first)

  /**
   * From the sections' JSON texts (either may be empty); relative configuration paths resolve
   * against baseDir. Errors name source and the key path ("/display/stereo").
   */
  static ViewerSetup fromSceneSections(const std::string& displayJson,
    const std::string& headJson,
    const std::string& source,
    const std::string& baseDir);
};
} // namespace parallax

#endif
