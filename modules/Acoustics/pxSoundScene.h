// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxSoundScene_h
#define pxSoundScene_h

#include "ParallaxAcousticsModule.h"

#include "pxDirectivity.h"
#include "pxHeadTrackFile.h"
#include "pxOfflineRenderer.h"
#include "pxStreamingRenderer.h"

#include <functional>
#include <map>
#include <memory>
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
  using Keyframe = HeadKeyframe;
  struct SourceSpec
  {
    std::string Name;
    std::string File;   // resolved path, or empty for a generated signal
    std::string Signal; // a SoundSourceRegistry type ("noise", "sine", ...) if no File
    std::map<std::string, double> SignalParameters; // plugins/#9: the signal's numbers
    double Frequency = 440;                         // sine
    double LevelDb = -20;                           // generated signals, dBFS RMS
    double GainDb = 0;
    bool Loop = true;
    Vec3 Position{ 0, 0, -2 };
    std::string Node;   // scene node whose world position is used (plus Position)
    bool Orbit = false; // circle about Position (horizontal)
    double OrbitRadius = 1;
    double OrbitPeriod = 4; // seconds per turn, counter-clockwise seen from above
    Directivity Pattern;    // default omnidirectional
  };
  using NodeLookup = std::function<std::optional<Vec3>(const std::string&)>;

  std::string Hrtf; // resolved path; empty: HrtfSet::defaultPath()
  double SampleRate = 48000;
  double Duration = 0; // seconds; 0: longest non-looping file (10 s if all loop)
  std::vector<Keyframe> Listener{ Keyframe{} };
  std::vector<SourceSpec> Sources;
  double SpeakerLeft = 30, SpeakerRight = -30, SpeakerDistance = 2.0, Beta = 1e-3;
  /** Recompute the crosstalk-cancellation filters from the tracked head (loudspeakers.track). */
  bool TrackHead = true;
  /** Where the listener's keyframes came from: "" (the scene), or the trajectory CSV's path. */
  std::string Trajectory;

  /** Parse the section's JSON text; baseDir resolves relative file names. */
  static SoundScene parse(const std::string& json,
    const std::string& sceneFile,
    const std::string& baseDir);

  /** The listener's head pose (head frame x right, y up, -z forward) at time t. */
  Transform headPose(double t) const;

  /**
   * The sound sources with their signals (sound files read, signals generated) and positions
   * over time. nodePosition maps a node name to its world position (nullopt: unknown node, an
   * error).
   */
  std::vector<StreamingRenderer::Source> sources(const NodeLookup& nodePosition) const;

  /**
   * A block renderer of the scene (headphones, or loudspeaker feeds with crosstalk
   * cancellation calibrated for the listener's first pose, recomputed from the tracked head
   * when TrackHead): what real-time output pulls and render() collects. realTime: the
   * crosstalk filters are redesigned on a worker thread, never in the audio callback
   * (TrackedCrosstalk::Settings::Asynchronous); offline rendering designs in line (the same
   * samples every run).
   */
  std::unique_ptr<StreamingRenderer> stream(bool crosstalkCancellation,
    const NodeLookup& nodePosition,
    bool realTime = false) const;

  /** Render to a binaural signal (or loudspeaker feeds with crosstalk cancellation). */
  SoundBuffer render(bool crosstalkCancellation,
    const NodeLookup& nodePosition,
    Reporter* reporter) const;
};
} // namespace parallax

#endif
