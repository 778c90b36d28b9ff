// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxSoundScene_h
#define pxSoundScene_h

#include "ParallaxAcousticsModule.h"

#include "pxOfflineRenderer.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace parallax
{
class Reporter;

/**
 * The "sounds" section of a scene file (docs/user/acoustics.md): sound sources (a sound file
 * or a generated signal; at a fixed position, attached to a scene node, or on an orbit), the
 * listener (position and yaw, or keyframes of both: a head trajectory), the HRTF file and the
 * loudspeaker layout for crosstalk cancellation. parse() validates everything and throws
 * parallax::Error naming the scene file and the JSON path of the bad value.
 */
struct PARALLAXACOUSTICS_EXPORT SoundScene
{
  struct Keyframe
  {
    double Time = 0;
    Vec3 Position{ 0, 0, 0 };
    double Yaw = 0; // degrees, positive turns left (about +y)
  };
  struct SourceSpec
  {
    std::string Name;
    std::string File;       // resolved path, or empty for a generated signal
    std::string Signal;     // "noise" or "sine" when File is empty
    double Frequency = 440; // sine
    double LevelDb = -20;   // generated signals, dBFS RMS
    double GainDb = 0;
    bool Loop = true;
    Vec3 Position{ 0, 0, -2 };
    std::string Node;   // scene node whose world position is used (plus Position)
    bool Orbit = false; // circle about Position (horizontal)
    double OrbitRadius = 1;
    double OrbitPeriod = 4; // seconds per turn, counter-clockwise seen from above
  };

  std::string Hrtf; // resolved path; empty: HrtfSet::defaultPath()
  double SampleRate = 48000;
  double Duration = 0; // seconds; 0: longest non-looping file (10 s if all loop)
  std::vector<Keyframe> Listener{ Keyframe{} };
  std::vector<SourceSpec> Sources;
  double SpeakerLeft = 30, SpeakerRight = -30, SpeakerDistance = 2.0, Beta = 1e-3;

  /** Parse the section's JSON text; baseDir resolves relative file names. */
  static SoundScene parse(const std::string& json,
    const std::string& sceneFile,
    const std::string& baseDir);

  /** The listener's head pose (head frame x right, y up, -z forward) at time t. */
  Transform headPose(double t) const;

  /**
   * Render to a binaural signal (or loudspeaker feeds with crosstalk cancellation).
   * nodePosition maps a node name to its world position (nullopt: unknown node, an error).
   */
  SoundBuffer render(bool crosstalkCancellation,
    const std::function<std::optional<Vec3>(const std::string&)>& nodePosition,
    Reporter* reporter) const;
};
} // namespace parallax

#endif
