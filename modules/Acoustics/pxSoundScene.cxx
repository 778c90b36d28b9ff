// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxSoundScene.h"

#include "pxCrosstalkCanceller.h"
#include "pxError.h"
#include "pxHrtfLookup.h"
#include "pxHrtfSet.h"
#include "pxReporter.h"
#include "pxSoundFile.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

namespace parallax
{
namespace
{
using nlohmann::json;
constexpr double Pi = 3.14159265358979323846;

struct Reader
{
  std::string File;
  [[noreturn]] void fail(const std::string& where, const std::string& why) const
  {
    throw Error(File, "sounds" + where + ": " + why);
  }
  double number(const json& j,
    const std::string& key,
    const std::string& where,
    double def,
    double lo,
    double hi) const
  {
    if (!j.contains(key))
    {
      return def;
    }
    const json& v = j[key];
    if (!v.is_number() || !std::isfinite(v.get<double>()))
    {
      fail(where + "." + key, "expected a number");
    }
    const double d = v.get<double>();
    if (d < lo || d > hi)
    {
      fail(
        where + "." + key, "must be between " + std::to_string(lo) + " and " + std::to_string(hi));
    }
    return d;
  }
  Vec3 vec3(const json& j, const std::string& key, const std::string& where, const Vec3& def) const
  {
    if (!j.contains(key))
    {
      return def;
    }
    const json& v = j[key];
    if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() ||
        !v[2].is_number())
    {
      fail(where + "." + key, "expected [x, y, z]");
    }
    Vec3 r{ v[0].get<double>(), v[1].get<double>(), v[2].get<double>() };
    for (double c : r)
    {
      if (!std::isfinite(c))
      {
        fail(where + "." + key, "not finite");
      }
    }
    return r;
  }
  std::string text(const json& j, const std::string& key, const std::string& where) const
  {
    if (!j.contains(key))
    {
      return "";
    }
    if (!j[key].is_string())
    {
      fail(where + "." + key, "expected a string");
    }
    return j[key].get<std::string>();
  }
};

std::string resolve(const std::string& baseDir, const std::string& file)
{
  if (file.empty() || std::filesystem::path(file).is_absolute() || baseDir.empty())
  {
    return file;
  }
  return (std::filesystem::path(baseDir) / file).string();
}
}

SoundScene SoundScene::parse(const std::string& text,
  const std::string& sceneFile,
  const std::string& baseDir)
{
  Reader r{ sceneFile };
  json j;
  try
  {
    j = json::parse(text);
  }
  catch (const json::exception& e)
  {
    r.fail("", std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object())
  {
    r.fail("", "expected an object");
  }
  SoundScene s;
  s.Hrtf = resolve(baseDir, r.text(j, "hrtf", ""));
  s.SampleRate = r.number(j, "sample_rate", "", 48000, 8000, 192000);
  s.Duration = r.number(j, "duration", "", 0, 0, 3600);
  if (j.contains("listener"))
  {
    const json& l = j["listener"];
    if (!l.is_object())
    {
      r.fail(".listener", "expected an object");
    }
    s.Listener.clear();
    if (l.contains("keyframes"))
    {
      if (!l["keyframes"].is_array() || l["keyframes"].empty())
      {
        r.fail(".listener.keyframes", "expected a non-empty array");
      }
      for (std::size_t i = 0; i < l["keyframes"].size(); ++i)
      {
        const json& k = l["keyframes"][i];
        const std::string where = ".listener.keyframes[" + std::to_string(i) + "]";
        if (!k.is_object())
        {
          r.fail(where, "expected an object");
        }
        Keyframe f;
        f.Time = r.number(k, "time", where, 0, 0, 3600);
        f.Position = r.vec3(k, "position", where, { 0, 0, 0 });
        f.Yaw = r.number(k, "yaw", where, 0, -1e6, 1e6);
        if (!s.Listener.empty() && f.Time <= s.Listener.back().Time)
        {
          r.fail(where + ".time", "keyframe times must increase");
        }
        s.Listener.push_back(f);
      }
    }
    else
    {
      Keyframe f;
      f.Position = r.vec3(l, "position", ".listener", { 0, 0, 0 });
      f.Yaw = r.number(l, "yaw", ".listener", 0, -1e6, 1e6);
      s.Listener.push_back(f);
    }
  }
  if (!j.contains("sources") || !j["sources"].is_array() || j["sources"].empty())
  {
    r.fail(".sources", "expected a non-empty array of sound sources");
  }
  for (std::size_t i = 0; i < j["sources"].size(); ++i)
  {
    const json& o = j["sources"][i];
    const std::string where = ".sources[" + std::to_string(i) + "]";
    if (!o.is_object())
    {
      r.fail(where, "expected an object");
    }
    SourceSpec src;
    src.Name = r.text(o, "name", where);
    src.File = resolve(baseDir, r.text(o, "file", where));
    if (src.File.empty())
    {
      if (!o.contains("signal") || !o["signal"].is_object())
      {
        r.fail(where, "needs a \"file\" or a \"signal\" object");
      }
      const json& g = o["signal"];
      src.Signal = r.text(g, "type", where + ".signal");
      if (src.Signal != "noise" && src.Signal != "sine")
      {
        r.fail(where + ".signal.type", "expected \"noise\" or \"sine\"");
      }
      src.Frequency = r.number(g, "frequency", where + ".signal", 440, 1, 20000);
      src.LevelDb = r.number(g, "level_db", where + ".signal", -20, -120, 0);
    }
    src.GainDb = r.number(o, "gain_db", where, 0, -120, 40);
    if (o.contains("loop"))
    {
      if (!o["loop"].is_boolean())
      {
        r.fail(where + ".loop", "expected true or false");
      }
      src.Loop = o["loop"].get<bool>();
    }
    src.Node = r.text(o, "node", where);
    src.Position =
      r.vec3(o, "position", where, src.Node.empty() ? Vec3{ 0, 0, -2 } : Vec3{ 0, 0, 0 });
    if (o.contains("orbit"))
    {
      const json& b = o["orbit"];
      if (!b.is_object())
      {
        r.fail(where + ".orbit", "expected an object");
      }
      src.Orbit = true;
      src.OrbitRadius = r.number(b, "radius", where + ".orbit", 1, 0, 1000);
      src.OrbitPeriod = r.number(b, "period", where + ".orbit", 4, 0.05, 1e6);
    }
    s.Sources.push_back(src);
  }
  if (j.contains("loudspeakers"))
  {
    const json& c = j["loudspeakers"];
    if (!c.is_object())
    {
      r.fail(".loudspeakers", "expected an object");
    }
    if (c.contains("azimuths"))
    {
      const json& a = c["azimuths"];
      if (!a.is_array() || a.size() != 2 || !a[0].is_number() || !a[1].is_number() ||
          a[0].get<double>() == a[1].get<double>())
      {
        r.fail(".loudspeakers.azimuths", "expected two different azimuths in degrees");
      }
      s.SpeakerLeft = std::max(a[0].get<double>(), a[1].get<double>());
      s.SpeakerRight = std::min(a[0].get<double>(), a[1].get<double>());
    }
    s.SpeakerDistance = r.number(c, "distance", ".loudspeakers", 2.0, 0.5, 100);
    s.Beta = r.number(c, "beta", ".loudspeakers", 1e-3, 0, 100);
  }
  return s;
}

Transform SoundScene::headPose(double t) const
{
  const Keyframe* a = &this->Listener.front();
  const Keyframe* b = a;
  for (std::size_t i = 0; i + 1 < this->Listener.size(); ++i)
  {
    if (t >= this->Listener[i].Time)
    {
      a = &this->Listener[i];
      b = &this->Listener[i + 1];
    }
  }
  if (t >= this->Listener.back().Time)
  {
    a = b = &this->Listener.back();
  }
  const double span = b->Time - a->Time;
  const double w = span > 0 ? std::clamp((t - a->Time) / span, 0.0, 1.0) : 0.0;
  Vec3 p;
  for (int c = 0; c < 3; ++c)
  {
    p[c] = a->Position[c] + w * (b->Position[c] - a->Position[c]);
  }
  const double yaw = a->Yaw + w * (b->Yaw - a->Yaw);
  return Transform::translation(p) * Transform::rotation(yaw, { 0, 1, 0 });
}

SoundBuffer SoundScene::render(bool crosstalkCancellation,
  const std::function<std::optional<Vec3>(const std::string&)>& nodePosition,
  Reporter* reporter) const
{
  const std::string hrtf = this->Hrtf.empty() ? HrtfSet::defaultPath() : this->Hrtf;
  const HrtfSet set = HrtfSet::load(hrtf, this->SampleRate);
  const HrtfLookup lookup(set);
  std::vector<OfflineRenderer::Source> sources;
  bool anyFinite = false;
  std::mt19937 rng(12345);
  for (const auto& spec : this->Sources)
  {
    OfflineRenderer::Source src;
    src.Gain = std::pow(10.0, spec.GainDb / 20.0);
    src.Loop = spec.Loop;
    if (!spec.File.empty())
    {
      const SoundBuffer sound = SoundFile::read(spec.File);
      if (std::fabs(sound.SampleRate - this->SampleRate) > 1e-6)
      {
        throw Error(spec.File,
          "sample rate " + std::to_string(sound.SampleRate) +
            " Hz differs from the scene's sounds.sample_rate " + std::to_string(this->SampleRate));
      }
      src.Signal = sound.mono();
      anyFinite = anyFinite || !spec.Loop;
    }
    else
    {
      // One second of the generated signal, looped (a whole number of sine periods).
      const double rms = std::pow(10.0, spec.LevelDb / 20.0);
      std::size_t n = static_cast<std::size_t>(this->SampleRate);
      if (spec.Signal == "sine")
      {
        const double periods = std::max(1.0, std::round(spec.Frequency));
        n = static_cast<std::size_t>(std::lround(periods / spec.Frequency * this->SampleRate));
        src.Signal.resize(n);
        for (std::size_t i = 0; i < n; ++i)
        {
          src.Signal[i] = static_cast<float>(
            std::sqrt(2.0) * rms *
            std::sin(2 * Pi * periods * static_cast<double>(i) / static_cast<double>(n)));
        }
      }
      else
      {
        std::normal_distribution<float> g(0.0f, static_cast<float>(rms));
        src.Signal.resize(n);
        for (auto& v : src.Signal)
        {
          v = g(rng);
        }
      }
      src.Loop = true;
    }
    Vec3 base = spec.Position;
    if (!spec.Node.empty())
    {
      const std::optional<Vec3> p = nodePosition ? nodePosition(spec.Node) : std::nullopt;
      if (!p)
      {
        throw Error("sounds",
          "source '" + spec.Name + "' refers to node '" + spec.Node +
            "', which is not in the scene");
      }
      for (int c = 0; c < 3; ++c)
      {
        base[c] += (*p)[c];
      }
    }
    if (spec.Orbit)
    {
      const double radius = spec.OrbitRadius, period = spec.OrbitPeriod;
      src.Position = [base, radius, period](double t)
      {
        const double a = 2 * Pi * t / period;
        return Vec3{ base[0] - radius * std::sin(a), base[1], base[2] - radius * std::cos(a) };
      };
    }
    else
    {
      src.Position = [base](double) { return base; };
    }
    sources.push_back(std::move(src));
  }
  double duration = this->Duration;
  if (duration <= 0 && !anyFinite)
  {
    duration = 10.0;
  }
  BinauralRenderer::Settings settings;
  SoundBuffer out = OfflineRenderer::renderBinaural(
    lookup, sources, [this](double t) { return this->headPose(t); }, duration, settings, reporter);
  if (!crosstalkCancellation)
  {
    return out;
  }
  CrosstalkCanceller::Geometry g;
  g.LeftAzimuth = this->SpeakerLeft;
  g.RightAzimuth = this->SpeakerRight;
  g.Distance = this->SpeakerDistance;
  CrosstalkCanceller::Settings cs;
  cs.Beta = this->Beta;
  const auto plant = CrosstalkCanceller::plant(lookup, g, set.taps() + 32);
  const auto filters = CrosstalkCanceller::designClosedForm(plant, cs);
  return OfflineRenderer::crosstalkCancel(out, filters);
}
} // namespace parallax
