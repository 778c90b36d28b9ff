// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxSoundSourceRegistry_h
#define pxSoundSourceRegistry_h

#include "ParallaxAcousticsModule.h"

#include <functional>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace parallax
{
/** One declared number of a generated sound ("frequency", "level_db", ...). */
struct PARALLAXACOUSTICS_EXPORT SoundSourceParameter
{
  std::string Name;
  double Default = 0.0;
  double Minimum = -std::numeric_limits<double>::infinity();
  double Maximum = std::numeric_limits<double>::infinity();
  std::string Help;
};

/** What a generator gets: complete, validated parameters and the scene's sample rate. */
struct PARALLAXACOUSTICS_EXPORT SoundSourceRequest
{
  double SampleRate = 48000.0;
  std::map<std::string, double> Parameters;
  /** The scene's random generator (seeded: renders are reproducible). */
  std::mt19937* Random = nullptr;

  double number(const std::string& name) const;
};

/**
 * A named sound-source generator: a scene's "sounds" source with
 * "signal": {"type": NAME, PARAMETER: value, ...}. Generate returns one period of a mono
 * signal at the request's sample rate; the renderer loops it.
 */
struct PARALLAXACOUSTICS_EXPORT SoundSourceEntry
{
  std::string Name;
  std::string Label;
  std::string Help;
  std::vector<SoundSourceParameter> Parameters;
  std::function<std::vector<float>(const SoundSourceRequest& request)> Generate;
  /** "built-in" or the plugin's name. */
  std::string Provider = "built-in";
};

/**
 * The registry of sound-source generators behind the scene file's "sounds" signals and
 * plugins (PluginRegistrar::addSoundSource). Built-ins: sine (frequency, level_db) and noise
 * (level_db, Gaussian white noise). A later entry with the same name replaces the earlier one.
 */
class PARALLAXACOUSTICS_EXPORT SoundSourceRegistry
{
public:
  SoundSourceRegistry() = default;
  static SoundSourceRegistry& instance();
  static void registerBuiltins(SoundSourceRegistry& registry);

  void add(SoundSourceEntry entry);
  const SoundSourceEntry* find(const std::string& name) const;
  const std::vector<SoundSourceEntry>& entries() const { return this->Entries; }
  std::string names() const;

  /**
   * given with defaults filled in; "" if valid, else the reason naming the parameter
   * (unknown type or parameter, out of range).
   */
  std::string complete(const std::string& name, std::map<std::string, double>& parameters) const;
  /** Generate a validated signal; throws parallax::Error naming the type. */
  std::vector<float> generate(const std::string& name,
    const std::map<std::string, double>& parameters,
    double sampleRate,
    std::mt19937& random) const;

private:
  std::vector<SoundSourceEntry> Entries;
};
} // namespace parallax

#endif
