// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxShadingOverrides.h"

#include "pxError.h"
#include "pxScene.h"
#include "pxShadingSettings.h"

#include <cmath>
#include <sstream>

namespace parallax
{
namespace
{
std::vector<std::string> split(const std::string& text, char sep)
{
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, sep))
  {
    parts.push_back(part);
  }
  if (!text.empty() && text.back() == sep)
  {
    parts.emplace_back();
  }
  return parts;
}

bool number(const std::string& text, double& out)
{
  std::istringstream in(text);
  char extra = 0;
  return (in >> out) && !(in >> extra) && std::isfinite(out);
}
} // namespace

void ShadingOverrides::applyTo(Scene& scene) const
{
  if (this->empty())
  {
    return;
  }
  ShadingSettings s = ShadingSettings::fromScene(scene);
  if (this->Highlight)
  {
    s.Highlight = this->Highlight;
  }
  if (!this->Lights.empty())
  {
    if (this->Lights.size() > static_cast<std::size_t>(ShadingSettings::MaxLights))
    {
      throw Error("--light",
        "at most " + std::to_string(ShadingSettings::MaxLights) + " lights are supported");
    }
    s.Lights = this->Lights;
  }
  s.ClipPlanes.insert(s.ClipPlanes.end(), this->ClipPlanes.begin(), this->ClipPlanes.end());
  for (NodeId id : scene.depthFirst())
  {
    const Node& node = scene.at(id);
    if (node.Object.Type == ObjectSpec::Kind::None)
    {
      continue;
    }
    if (!this->Look.empty())
    {
      ShadingMaterial& m = s.Objects[node.Name].Look;
      const ShadingMaterial& o = this->Look;
      m.Ambient = o.Ambient ? o.Ambient : m.Ambient;
      m.Diffuse = o.Diffuse ? o.Diffuse : m.Diffuse;
      m.Specular = o.Specular ? o.Specular : m.Specular;
      m.SpecularPower = o.SpecularPower ? o.SpecularPower : m.SpecularPower;
      m.SpecularColor = o.SpecularColor ? o.SpecularColor : m.SpecularColor;
    }
    const std::size_t planes = s.planesFor(node.Name).size();
    if (planes > static_cast<std::size_t>(ShadingSettings::MaxClipPlanes))
    {
      throw Error("--clip-plane",
        "'" + node.Name + "' would have " + std::to_string(planes) + " clipping planes; at most " +
          std::to_string(ShadingSettings::MaxClipPlanes) + " are supported");
    }
  }
  // Round trip through the section's own checks (ranges of the values given on the command
  // line).
  s = ShadingSettings::fromJson(s.toJson(), "command line");
  s.store(scene);
}

SoftwareLight ShadingOverrides::parseLight(const std::string& text, const std::string& source)
{
  const std::vector<std::string> parts = split(text, ':');
  auto fail = [&](const std::string& why)
  {
    throw Error(source,
      why + " in '" + text +
        "' (expected directional:x,y,z[:camera|world][:intensity] or point:x,y,z[:intensity])");
  };
  if (parts.size() < 2 || (parts[0] != "directional" && parts[0] != "point"))
  {
    fail("unknown light type");
  }
  const std::vector<std::string> xyz = split(parts[1], ',');
  Vec3 v{ 0, 0, 0 };
  if (xyz.size() != 3)
  {
    fail("three coordinates needed");
  }
  for (std::size_t i = 0; i < 3; ++i)
  {
    if (!number(xyz[i], v[i]))
    {
      fail("'" + xyz[i] + "' is not a number");
    }
  }
  SoftwareLight l = parts[0] == "point"
                      ? SoftwareLight::point(v, SoftwareLight::Frame::World)
                      : SoftwareLight::directional(v, SoftwareLight::Frame::Camera);
  if (l.Kind == SoftwareLight::Type::Directional && v[0] == 0 && v[1] == 0 && v[2] == 0)
  {
    fail("the direction is zero");
  }
  std::size_t next = 2;
  if (next < parts.size() && (parts[next] == "camera" || parts[next] == "world"))
  {
    if (l.Kind == SoftwareLight::Type::Point && parts[next] == "camera")
    {
      fail("point lights are world lights");
    }
    l.Space = parts[next] == "world" ? SoftwareLight::Frame::World : SoftwareLight::Frame::Camera;
    ++next;
  }
  if (next < parts.size())
  {
    double intensity = 0.0;
    if (!number(parts[next], intensity) || intensity < 0.0 || intensity > 100.0)
    {
      fail("the intensity must be a number in [0, 100]");
    }
    l.Intensity = intensity;
    ++next;
  }
  if (next != parts.size())
  {
    fail("too many parts");
  }
  return l;
}
} // namespace parallax
