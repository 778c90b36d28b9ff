// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxSoundScene.h"

#include "pxCrosstalkCanceller.h"
#include "pxError.h"
#include "pxHeadTrial.h"
#include "pxHrtfLookup.h"
#include "pxHrtfSet.h"
#include "pxReporter.h"
#include "pxSoundFile.h"
#include "pxSoundSourceRegistry.h" // plugins/#9
#include "pxTrackedCrosstalk.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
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

Directivity readDirectivity(const Reader& r, const json& d, const std::string& where)
{
  if (!d.is_object())
  {
    r.fail(where, "expected an object such as {\"pattern\": \"cardioid\", \"axis\": [0, 0, 1]}");
  }
  const Vec3 axis = r.vec3(d, "axis", where, { 0, 0, 1 });
  if (axis[0] == 0 && axis[1] == 0 && axis[2] == 0)
  {
    r.fail(where + ".axis", "must not be zero");
  }
  if (d.contains("alpha"))
  {
    return Directivity::firstOrder(r.number(d, "alpha", where, 1, 0, 1), axis);
  }
  const std::string name = r.text(d, "pattern", where);
  try
  {
    return Directivity::pattern(name.empty() ? "omni" : name, axis);
  }
  catch (const Error& e)
  {
    r.fail(where + ".pattern", e.reason());
  }
}

std::vector<HeadKeyframe> readTrajectory(const Reader& r,
  const json& t,
  const std::string& baseDir,
  std::string& path)
{
  const std::string where = ".listener.trajectory";
  HeadTrackFile::Options o;
  if (t.is_string())
  {
    path = resolve(baseDir, t.get<std::string>());
  }
  else if (t.is_object())
  {
    path = resolve(baseDir, r.text(t, "file", where));
    o.Segment = r.text(t, "segment", where);
    if (t.contains("up"))
    {
      o.Up = r.text(t, "up", where);
      if (o.Up != "y" && o.Up != "z")
      {
        r.fail(where + ".up", "expected \"y\" or \"z\"");
      }
    }
    const std::string unit = r.text(t, "unit", where);
    o.ScaleSet = !unit.empty();
    if (unit == "mm")
    {
      o.Scale = 0.001;
    }
    else if (unit == "cm")
    {
      o.Scale = 0.01;
    }
    else if (!unit.empty() && unit != "m")
    {
      r.fail(where + ".unit", "expected \"m\", \"cm\" or \"mm\"");
    }
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(),
      ext.end(),
      ext.begin(),
      [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".c3d" || ext == ".trc" || t.contains("segments") || t.contains("static"))
    {
      // A motion-capture trial: the head segment fitted frame by frame (pxHeadTrial.h).
      if (path.empty())
      {
        r.fail(where + ".file", "missing");
      }
      HeadTrial::Options h;
      h.Up = o.Up;
      h.Scale = o.ScaleSet ? o.Scale : 0.0;
      h.Markers = { o.Markers.begin(), o.Markers.end() };
      if (t.contains("markers"))
      {
        const json& m = t["markers"];
        h.Markers.clear();
        for (std::size_t i = 0; m.is_array() && i < m.size(); ++i)
        {
          if (!m[i].is_string())
          {
            r.fail(where + ".markers", "expected marker names");
          }
          h.Markers.push_back(m[i].get<std::string>());
        }
        if (!m.is_array() || h.Markers.size() < 3)
        {
          r.fail(where + ".markers", "expected at least 3 head-segment markers");
        }
      }
      if (t.contains("segments"))
      {
        h.Markers.clear();
        h.SegmentFile = resolve(baseDir, r.text(t, "segments", where));
        h.Segment = o.Segment;
      }
      h.StaticTrial = resolve(baseDir, r.text(t, "static", where));
      if (t.contains("head_centre"))
      {
        h.Centre = r.vec3(t, "head_centre", where, { 0, 0, 0 });
      }
      h.FacingYaw = r.number(t, "facing_yaw", where, 0, -360, 360);
      h.Offset = r.vec3(t, "offset", where, { 0, 0, 0 });
      h.TimeOffset = r.number(t, "time_offset", where, 0, -3600, 3600);
      return HeadTrial::fit(path, h).Keyframes;
    }
    if (t.contains("markers"))
    {
      const json& m = t["markers"];
      if (!m.is_array() || m.size() != 4 || !m[0].is_string() || !m[1].is_string() ||
          !m[2].is_string() || !m[3].is_string())
      {
        r.fail(where + ".markers",
          "expected the four head markers [left front, right front, left back, right back]");
      }
      for (std::size_t i = 0; i < 4; ++i)
      {
        o.Markers[i] = m[i].get<std::string>();
      }
    }
    o.Centre = r.vec3(t, "head_centre", where, { 0, 0, 0 });
    o.FacingYaw = r.number(t, "facing_yaw", where, 0, -360, 360);
    o.Offset = r.vec3(t, "offset", where, { 0, 0, 0 });
    o.TimeOffset = r.number(t, "time_offset", where, 0, -3600, 3600);
  }
  else
  {
    r.fail(where, "expected a CSV file name or an object with \"file\"");
  }
  if (path.empty())
  {
    r.fail(where + ".file", "missing");
  }
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(),
    ext.end(),
    ext.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".c3d" || ext == ".trc")
  {
    HeadTrial::Options h; // the Plug-in Gait head markers
    h.Markers = { o.Markers.begin(), o.Markers.end() };
    return HeadTrial::fit(path, h).Keyframes;
  }
  return HeadTrackFile::read(path, o);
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
        f.Pitch = r.number(k, "pitch", where, 0, -90, 90);
        f.Roll = r.number(k, "roll", where, 0, -1e6, 1e6);
        if (!s.Listener.empty() && f.Time <= s.Listener.back().Time)
        {
          r.fail(where + ".time", "keyframe times must increase");
        }
        s.Listener.push_back(f);
      }
    }
    else if (l.contains("trajectory"))
    {
      s.Listener = readTrajectory(r, l["trajectory"], baseDir, s.Trajectory);
    }
    else
    {
      Keyframe f;
      f.Position = r.vec3(l, "position", ".listener", { 0, 0, 0 });
      f.Yaw = r.number(l, "yaw", ".listener", 0, -1e6, 1e6);
      f.Pitch = r.number(l, "pitch", ".listener", 0, -90, 90);
      f.Roll = r.number(l, "roll", ".listener", 0, -1e6, 1e6);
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
      // Plugins/#9 hook: signal types and their numbers come from SoundSourceRegistry
      // (sine and noise built in, more from plugins).
      for (auto it = g.begin(); it != g.end(); ++it)
      {
        if (it.key() != "type" && !it.value().is_number())
        {
          r.fail(where + ".signal." + it.key(), "expected a number");
        }
        if (it.key() != "type")
        {
          src.SignalParameters[it.key()] = it.value().get<double>();
        }
      }
      const std::string why =
        SoundSourceRegistry::instance().complete(src.Signal, src.SignalParameters);
      if (!why.empty())
      {
        r.fail(
          where + ".signal" + (SoundSourceRegistry::instance().find(src.Signal) ? "" : ".type"),
          why);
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
    if (o.contains("directivity"))
    {
      src.Pattern = readDirectivity(r, o["directivity"], where + ".directivity");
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
    if (c.contains("track"))
    {
      if (!c["track"].is_boolean())
      {
        r.fail(".loudspeakers.track", "expected true or false");
      }
      s.TrackHead = c["track"].get<bool>();
    }
  }
  return s;
}

Transform SoundScene::headPose(double t) const
{
  // The last keyframe at or before t (the first one before the start), and the one after.
  const auto after = std::upper_bound(this->Listener.begin(),
    this->Listener.end(),
    t,
    [](double time, const Keyframe& k) { return time < k.Time; });
  const Keyframe* a = after == this->Listener.begin() ? &this->Listener.front() : &*(after - 1);
  const Keyframe* b =
    after == this->Listener.end() || after == this->Listener.begin() ? a : &*after;
  const double span = b->Time - a->Time;
  const double w = span > 0 ? std::clamp((t - a->Time) / span, 0.0, 1.0) : 0.0;
  Vec3 p;
  for (int c = 0; c < 3; ++c)
  {
    p[c] = a->Position[c] + w * (b->Position[c] - a->Position[c]);
  }
  Keyframe k;
  k.Position = p;
  k.Yaw = a->Yaw + w * (b->Yaw - a->Yaw);
  k.Pitch = a->Pitch + w * (b->Pitch - a->Pitch);
  k.Roll = a->Roll + w * (b->Roll - a->Roll);
  return k.pose();
}

std::vector<StreamingRenderer::Source> SoundScene::sources(const NodeLookup& nodePosition) const
{
  std::vector<OfflineRenderer::Source> sources;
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
    }
    else
    {
      // Plugins/#9 hook: the generator of SoundSourceRegistry (one period, looped). The
      // fixed fields count for the built-ins when code fills SourceSpec without parameters.
      std::map<std::string, double> parameters = spec.SignalParameters;
      if (spec.Signal == "sine")
      {
        parameters.emplace("frequency", spec.Frequency);
      }
      if (spec.Signal == "sine" || spec.Signal == "noise")
      {
        parameters.emplace("level_db", spec.LevelDb);
      }
      const std::vector<float> generated =
        SoundSourceRegistry::instance().generate(spec.Signal, parameters, this->SampleRate, rng);
      src.Signal.resize(generated.size());
      std::copy(generated.begin(), generated.end(), src.Signal.begin());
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
    src.Pattern = spec.Pattern;
    sources.push_back(std::move(src));
  }
  return sources;
}

std::unique_ptr<StreamingRenderer> SoundScene::stream(bool crosstalkCancellation,
  const NodeLookup& nodePosition,
  bool realTime) const
{
  const std::string hrtf = this->Hrtf.empty() ? HrtfSet::defaultPath() : this->Hrtf;
  auto lookup = std::make_shared<const HrtfLookup>(HrtfSet::load(hrtf, this->SampleRate));
  std::vector<StreamingRenderer::Source> list = this->sources(nodePosition);
  bool anyFinite = false;
  for (const auto& spec : this->Sources)
  {
    anyFinite = anyFinite || (!spec.File.empty() && !spec.Loop);
  }
  double duration = this->Duration;
  if (duration <= 0 && !anyFinite)
  {
    duration = 10.0;
  }
  BinauralRenderer::Settings settings;
  auto renderer = std::make_unique<StreamingRenderer>(
    lookup,
    std::move(list),
    [scene = *this](double t) { return scene.headPose(t); },
    duration,
    settings);
  if (crosstalkCancellation)
  {
    CrosstalkCanceller::Geometry g;
    g.LeftAzimuth = this->SpeakerLeft;
    g.RightAzimuth = this->SpeakerRight;
    g.Distance = this->SpeakerDistance;
    CrosstalkCanceller::Settings cs;
    cs.Beta = this->Beta;
    TrackedCrosstalk::Settings ts;
    ts.Track = this->TrackHead;
    ts.Asynchronous = realTime;
    // Calibrated for the listener's first pose: the loudspeakers stand where it put them.
    renderer->setCrosstalk(std::make_unique<TrackedCrosstalk>(
      *lookup, g, this->headPose(0), cs, ts, renderer->blockSize()));
  }
  return renderer;
}

SoundBuffer SoundScene::render(bool crosstalkCancellation,
  const NodeLookup& nodePosition,
  Reporter* reporter) const
{
  return this->stream(crosstalkCancellation, nodePosition)->renderAll(reporter);
}
} // namespace parallax
