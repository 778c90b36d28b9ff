// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxShadingSettings.h"

#include "pxError.h"
#include "pxScene.h"
#include "pxSoftwareOptions.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <set>

namespace parallax
{
namespace
{
using json = nlohmann::json;

const char* const SectionKey = "extensions";
const char* const ShadingKey = "shading";

/** Reads the "shading" object with errors that name the file and the JSON pointer. */
class SectionReader
{
public:
  explicit SectionReader(std::string source)
    : Source(std::move(source))
  {
  }

  [[noreturn]] void fail(const std::string& pointer, const std::string& what) const
  {
    throw Error(this->Source, "at /extensions/shading" + pointer + ": " + what);
  }

  void keys(const json& j, const std::string& p, const std::set<std::string>& allowed) const
  {
    if (!j.is_object())
    {
      this->fail(p, "must be an object");
    }
    for (auto it = j.begin(); it != j.end(); ++it)
    {
      if (!allowed.count(it.key()))
      {
        std::string list;
        for (const auto& k : allowed)
        {
          list += (list.empty() ? "" : ", ") + k;
        }
        this->fail(p + "/" + it.key(), "unknown key (expected one of " + list + ")");
      }
    }
  }

  double number(const json& j, const std::string& p, double lo, double hi) const
  {
    if (!j.is_number())
    {
      this->fail(p, "must be a number");
    }
    const double v = j.get<double>();
    if (!std::isfinite(v) || v < lo || v > hi)
    {
      this->fail(p, "must be between " + fmt(lo) + " and " + fmt(hi));
    }
    return v;
  }

  Vec3 vec3(const json& j, const std::string& p, bool nonZero) const
  {
    if (!j.is_array() || j.size() != 3)
    {
      this->fail(p, "must be an array of three numbers");
    }
    Vec3 v;
    for (std::size_t i = 0; i < 3; ++i)
    {
      if (!j[i].is_number() || !std::isfinite(j[i].get<double>()))
      {
        this->fail(p + "/" + std::to_string(i), "must be a finite number");
      }
      v[i] = j[i].get<double>();
    }
    if (nonZero && v[0] == 0 && v[1] == 0 && v[2] == 0)
    {
      this->fail(p, "must not be the zero vector");
    }
    return v;
  }

  Color3 color(const json& j, const std::string& p) const
  {
    const Vec3 v = this->vec3(j, p, false);
    for (std::size_t i = 0; i < 3; ++i)
    {
      if (v[i] < 0.0 || v[i] > 1.0)
      {
        this->fail(p + "/" + std::to_string(i), "must be between 0 and 1");
      }
    }
    return { v[0], v[1], v[2] };
  }

  std::vector<ClipPlane> planes(const json& j, const std::string& p) const
  {
    if (!j.is_array())
    {
      this->fail(p, "must be an array of planes");
    }
    if (j.size() > static_cast<std::size_t>(ShadingSettings::MaxClipPlanes))
    {
      this->fail(
        p, "at most " + std::to_string(ShadingSettings::MaxClipPlanes) + " planes are supported");
    }
    std::vector<ClipPlane> out;
    for (std::size_t i = 0; i < j.size(); ++i)
    {
      const std::string q = p + "/" + std::to_string(i);
      this->keys(j[i], q, { "normal", "d", "enabled" });
      if (!j[i].contains("normal"))
      {
        this->fail(q, "a plane needs a normal");
      }
      ClipPlane plane;
      plane.Normal = this->vec3(j[i]["normal"], q + "/normal", true);
      if (j[i].contains("d"))
      {
        plane.D = this->number(j[i]["d"], q + "/d", -1e300, 1e300);
      }
      if (j[i].contains("enabled"))
      {
        if (!j[i]["enabled"].is_boolean())
        {
          this->fail(q + "/enabled", "must be true or false");
        }
        plane.Enabled = j[i]["enabled"].get<bool>();
      }
      out.push_back(plane);
    }
    return out;
  }

  ShadingMaterial material(const json& j, const std::string& p) const
  {
    this->keys(j, p, { "ambient", "diffuse", "specular", "specular_power", "specular_color" });
    ShadingMaterial m;
    if (j.contains("ambient"))
    {
      m.Ambient = this->number(j["ambient"], p + "/ambient", 0.0, 1.0);
    }
    if (j.contains("diffuse"))
    {
      m.Diffuse = this->number(j["diffuse"], p + "/diffuse", 0.0, 1.0);
    }
    if (j.contains("specular"))
    {
      m.Specular = this->number(j["specular"], p + "/specular", 0.0, 1.0);
    }
    if (j.contains("specular_power"))
    {
      m.SpecularPower = this->number(j["specular_power"], p + "/specular_power", 0.0, 128.0);
    }
    if (j.contains("specular_color"))
    {
      m.SpecularColor = this->color(j["specular_color"], p + "/specular_color");
    }
    return m;
  }

  SoftwareLight light(const json& j, const std::string& p) const
  {
    this->keys(j, p, { "type", "direction", "position", "frame", "color", "intensity" });
    if (!j.contains("type") || !j["type"].is_string())
    {
      this->fail(p + "/type", "must be \"directional\" or \"point\"");
    }
    const std::string type = j["type"].get<std::string>();
    SoftwareLight l;
    if (type == "directional")
    {
      if (!j.contains("direction") || j.contains("position"))
      {
        this->fail(p, "a directional light has a direction (towards the light) and no position");
      }
      l.Kind = SoftwareLight::Type::Directional;
      l.Vector = this->vec3(j["direction"], p + "/direction", true);
      l.Space = SoftwareLight::Frame::Camera;
      if (j.contains("frame"))
      {
        const std::string frame = j["frame"].is_string() ? j["frame"].get<std::string>() : "";
        if (frame == "world")
        {
          l.Space = SoftwareLight::Frame::World;
        }
        else if (frame != "camera")
        {
          this->fail(p + "/frame", "must be \"camera\" or \"world\"");
        }
      }
    }
    else if (type == "point")
    {
      if (!j.contains("position") || j.contains("direction"))
      {
        this->fail(p, "a point light has a position (scene coordinates) and no direction");
      }
      if (j.contains("frame") && j["frame"] != "world")
      {
        this->fail(p + "/frame", "point lights are world lights (\"world\")");
      }
      l.Kind = SoftwareLight::Type::Point;
      l.Space = SoftwareLight::Frame::World;
      l.Vector = this->vec3(j["position"], p + "/position", false);
    }
    else
    {
      this->fail(p + "/type", "must be \"directional\" or \"point\", got \"" + type + "\"");
    }
    if (j.contains("color"))
    {
      l.Color = this->color(j["color"], p + "/color");
    }
    if (j.contains("intensity"))
    {
      l.Intensity = this->number(j["intensity"], p + "/intensity", 0.0, 100.0);
    }
    return l;
  }

private:
  static std::string fmt(double v)
  {
    std::string s = std::to_string(v);
    while (!s.empty() && s.back() == '0')
    {
      s.pop_back();
    }
    if (!s.empty() && s.back() == '.')
    {
      s.pop_back();
    }
    return s;
  }

  std::string Source;
};

json planesJson(const std::vector<ClipPlane>& planes)
{
  json a = json::array();
  for (const ClipPlane& p : planes)
  {
    json j = { { "normal", { p.Normal[0], p.Normal[1], p.Normal[2] } }, { "d", p.D } };
    if (!p.Enabled)
    {
      j["enabled"] = false;
    }
    a.push_back(j);
  }
  return a;
}

json toJsonValue(const ShadingSettings& s)
{
  json j = json::object();
  if (s.Highlight)
  {
    j["specular"] = ShadingSettings::highlightName(*s.Highlight);
  }
  if (!s.Lights.empty())
  {
    json lights = json::array();
    for (const SoftwareLight& l : s.Lights)
    {
      json o;
      const Vec3& v = l.Vector;
      if (l.Kind == SoftwareLight::Type::Directional)
      {
        o["type"] = "directional";
        o["direction"] = { v[0], v[1], v[2] };
        o["frame"] = l.Space == SoftwareLight::Frame::World ? "world" : "camera";
      }
      else
      {
        o["type"] = "point";
        o["position"] = { v[0], v[1], v[2] };
      }
      o["color"] = { l.Color[0], l.Color[1], l.Color[2] };
      o["intensity"] = l.Intensity;
      lights.push_back(o);
    }
    j["lights"] = lights;
  }
  if (!s.ClipPlanes.empty())
  {
    j["clip_planes"] = planesJson(s.ClipPlanes);
  }
  if (!s.Objects.empty())
  {
    json objects = json::object();
    for (const auto& [name, o] : s.Objects)
    {
      json e = json::object();
      const ShadingMaterial& m = o.Look;
      if (!m.empty())
      {
        json mj = json::object();
        if (m.Ambient)
        {
          mj["ambient"] = *m.Ambient;
        }
        if (m.Diffuse)
        {
          mj["diffuse"] = *m.Diffuse;
        }
        if (m.Specular)
        {
          mj["specular"] = *m.Specular;
        }
        if (m.SpecularPower)
        {
          mj["specular_power"] = *m.SpecularPower;
        }
        if (m.SpecularColor)
        {
          mj["specular_color"] = {
            (*m.SpecularColor)[0], (*m.SpecularColor)[1], (*m.SpecularColor)[2]
          };
        }
        e["material"] = mj;
      }
      if (!o.ClipPlanes.empty())
      {
        e["clip_planes"] = planesJson(o.ClipPlanes);
      }
      objects[name] = e;
    }
    j["objects"] = objects;
  }
  return j;
}
} // namespace

bool ShadingSettings::operator==(const ShadingSettings& o) const
{
  if (Highlight != o.Highlight || ClipPlanes != o.ClipPlanes || Objects != o.Objects ||
      Lights.size() != o.Lights.size())
  {
    return false;
  }
  for (std::size_t i = 0; i < Lights.size(); ++i)
  {
    const SoftwareLight& a = Lights[i];
    const SoftwareLight& b = o.Lights[i];
    if (a.Kind != b.Kind || a.Space != b.Space || a.Vector != b.Vector || a.Color != b.Color ||
        a.Intensity != b.Intensity)
    {
      return false;
    }
  }
  return true;
}

const ShadingSettings::Object* ShadingSettings::object(const std::string& name) const
{
  const auto it = this->Objects.find(name);
  return it == this->Objects.end() ? nullptr : &it->second;
}

std::vector<ClipPlane> ShadingSettings::planesFor(const std::string& name) const
{
  std::vector<ClipPlane> out;
  for (const ClipPlane& p : this->ClipPlanes)
  {
    if (p.Enabled)
    {
      out.push_back(p);
    }
  }
  if (const Object* o = this->object(name))
  {
    for (const ClipPlane& p : o->ClipPlanes)
    {
      if (p.Enabled)
      {
        out.push_back(p);
      }
    }
  }
  return out;
}

void ShadingSettings::applyTo(SoftwareOptions& options) const
{
  options.Highlight = this->highlight();
  if (!this->Lights.empty())
  {
    options.Lights = this->Lights;
  }
}

ShadingSettings ShadingSettings::fromScene(const Scene& scene, const std::string& source)
{
  const auto it = scene.Extensions.find(SectionKey);
  if (it == scene.Extensions.end())
  {
    return {};
  }
  json root;
  try
  {
    root = json::parse(it->second);
  }
  catch (const json::exception& e)
  {
    throw Error(source, std::string("the extensions section is not JSON: ") + e.what());
  }
  if (!root.is_object() || !root.contains(ShadingKey))
  {
    return {};
  }
  return fromJson(root[ShadingKey].dump(), source);
}

ShadingSettings ShadingSettings::fromJson(const std::string& text, const std::string& source)
{
  const SectionReader r(source);
  json j;
  try
  {
    j = json::parse(text);
  }
  catch (const json::exception& e)
  {
    r.fail("", std::string("not JSON: ") + e.what());
  }
  r.keys(j, "", { "specular", "lights", "clip_planes", "objects" });
  ShadingSettings s;
  if (j.contains("specular"))
  {
    PhongReflection::Highlight h = PhongReflection::Highlight::ReflectionVector;
    if (!j["specular"].is_string() || !parseHighlight(j["specular"].get<std::string>(), h))
    {
      r.fail("/specular", "must be \"phong\" (R.V) or \"blinn\" (N.H)");
    }
    s.Highlight = h;
  }
  if (j.contains("lights"))
  {
    const json& lights = j["lights"];
    if (!lights.is_array())
    {
      r.fail("/lights", "must be an array of lights");
    }
    if (lights.size() > static_cast<std::size_t>(MaxLights))
    {
      r.fail("/lights", "at most " + std::to_string(MaxLights) + " lights are supported");
    }
    for (std::size_t i = 0; i < lights.size(); ++i)
    {
      s.Lights.push_back(r.light(lights[i], "/lights/" + std::to_string(i)));
    }
  }
  if (j.contains("clip_planes"))
  {
    s.ClipPlanes = r.planes(j["clip_planes"], "/clip_planes");
  }
  if (j.contains("objects"))
  {
    const json& objects = j["objects"];
    if (!objects.is_object())
    {
      r.fail("/objects", "must be an object with node names as keys");
    }
    for (auto it = objects.begin(); it != objects.end(); ++it)
    {
      // JSON pointer escaping of the name: ~ -> ~0, / -> ~1.
      std::string escaped;
      for (char c : it.key())
      {
        escaped += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
      }
      const std::string p = "/objects/" + escaped;
      r.keys(it.value(), p, { "material", "clip_planes" });
      Object o;
      if (it.value().contains("material"))
      {
        o.Look = r.material(it.value()["material"], p + "/material");
      }
      if (it.value().contains("clip_planes"))
      {
        o.ClipPlanes = r.planes(it.value()["clip_planes"], p + "/clip_planes");
      }
      if (s.ClipPlanes.size() + o.ClipPlanes.size() > static_cast<std::size_t>(MaxClipPlanes))
      {
        r.fail(p + "/clip_planes",
          "the scene's and the object's planes together are more than " +
            std::to_string(MaxClipPlanes));
      }
      s.Objects[it.key()] = o;
    }
  }
  return s;
}

std::string ShadingSettings::toJson() const
{
  return toJsonValue(*this).dump();
}

std::optional<std::string> ShadingSettings::extensionsSection(const Scene& scene) const
{
  json root = json::object();
  const auto it = scene.Extensions.find(SectionKey);
  if (it != scene.Extensions.end())
  {
    try
    {
      root = json::parse(it->second);
    }
    catch (const json::exception&)
    {
      root = json::object();
    }
    if (!root.is_object())
    {
      root = json::object();
    }
  }
  if (this->empty())
  {
    root.erase(ShadingKey);
  }
  else
  {
    root[ShadingKey] = toJsonValue(*this);
  }
  if (root.empty())
  {
    return std::nullopt;
  }
  return root.dump();
}

void ShadingSettings::store(Scene& scene) const
{
  const std::optional<std::string> section = this->extensionsSection(scene);
  if (section)
  {
    scene.Extensions[SectionKey] = *section;
  }
  else
  {
    scene.Extensions.erase(SectionKey);
  }
}

bool ShadingSettings::parseHighlight(const std::string& text, PhongReflection::Highlight& out)
{
  if (text == "phong")
  {
    out = PhongReflection::Highlight::ReflectionVector;
    return true;
  }
  if (text == "blinn")
  {
    out = PhongReflection::Highlight::HalfVector;
    return true;
  }
  return false;
}

const char* ShadingSettings::highlightName(PhongReflection::Highlight h)
{
  return h == PhongReflection::Highlight::HalfVector ? "blinn" : "phong";
}
} // namespace parallax
