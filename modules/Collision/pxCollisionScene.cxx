// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxCollisionScene.h"

#include "pxError.h"
#include "pxGeometryCache.h"
#include "pxMeshFile.h"
#include "pxScene.h"
#include "pxSceneFile.h"

#include <nlohmann/json.hpp>

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkTriangleFilter.h>

#include <cmath>
#include <map>
#include <memory>

namespace parallax
{
namespace
{
using json = nlohmann::json;

std::array<double, 3> vector3(const json& j, const std::string& source, const std::string& key)
{
  if (!j.is_array() || j.size() != 3)
  {
    throw Error(source, key + ": expected three numbers");
  }
  std::array<double, 3> v{};
  for (std::size_t k = 0; k < 3; ++k)
  {
    if (!j[k].is_number() || !std::isfinite(j[k].get<double>()))
    {
      throw Error(source, key + ": expected three finite numbers");
    }
    v[k] = j[k].get<double>();
  }
  return v;
}

double number(const json& j, const std::string& source, const std::string& key, double lo)
{
  if (!j.is_number() || !std::isfinite(j.get<double>()) || j.get<double>() < lo)
  {
    throw Error(source, key + ": expected a number >= " + std::to_string(lo));
  }
  return j.get<double>();
}
} // namespace

CollisionScene CollisionScene::load(const std::string& path)
{
  return fromScene(SceneFile::load(path), path);
}

CollisionScene CollisionScene::fromScene(const Scene& scene, const std::string& source)
{
  CollisionScene result;
  json section = json::object();
  const auto ext = scene.Extensions.find("extensions");
  if (ext != scene.Extensions.end())
  {
    const json all = json::parse(ext->second);
    if (all.is_object() && all.contains("collision"))
    {
      section = all["collision"];
      if (!section.is_object())
      {
        throw Error(source, "extensions/collision: expected an object");
      }
    }
  }
  const std::string prefix = "extensions/collision/";
  if (section.contains("restitution"))
  {
    result.Options.Restitution =
      number(section["restitution"], source, prefix + "restitution", 0.0);
    if (result.Options.Restitution > 1.0)
    {
      throw Error(source, prefix + "restitution: expected a number in [0, 1]");
    }
  }
  double acceleration = 0.0;
  if (section.contains("max_acceleration"))
  {
    acceleration = number(section["max_acceleration"], source, prefix + "max_acceleration", 0.0);
  }
  result.Options.MaxAcceleration = acceleration;
  if (section.contains("frame_seconds"))
  {
    result.Options.FrameSeconds =
      number(section["frame_seconds"], source, prefix + "frame_seconds", 1e-6);
  }
  json bodies = section.contains("bodies") ? section["bodies"] : json::object();
  if (!bodies.is_object())
  {
    throw Error(source, prefix + "bodies: expected an object keyed by node name");
  }
  std::map<std::string, bool> used;
  for (auto it = bodies.begin(); it != bodies.end(); ++it)
  {
    used[it.key()] = false;
  }
  GeometryCache cache;
  Aabb all;
  for (NodeId id : scene.depthFirst())
  {
    const Node& node = scene.at(id);
    if (node.Object.Type == ObjectSpec::Kind::None || !scene.visibleInWorld(id))
    {
      continue;
    }
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputData(cache.object(node.Object, scene));
    triangles->PassVertsOff();
    triangles->PassLinesOff();
    triangles->Update();
    TriangleMesh mesh = meshFromPolyData(triangles->GetOutput());
    if (mesh.Triangles.empty())
    {
      throw Error(source, "node '" + node.Name + "': its surface has no triangles");
    }
    const Transform world = scene.worldTransform(id);
    for (auto& p : mesh.Points)
    {
      const auto q = world.applyPoint({ p[0], p[1], p[2] });
      p = { q[0], q[1], q[2] };
    }
    RigidBody body;
    body.Mesh = std::make_shared<const CollisionMesh>(std::move(mesh), node.Name);
    body.InverseMass = 0.0; // an obstacle unless listed
    const auto entry = bodies.find(node.Name);
    if (entry != bodies.end())
    {
      used[node.Name] = true;
      const json& b = *entry;
      const std::string key = prefix + "bodies/" + node.Name;
      if (!b.is_object())
      {
        throw Error(source, key + ": expected an object");
      }
      const bool fixed = b.contains("fixed") && b["fixed"].is_boolean() && b["fixed"].get<bool>();
      if (!fixed)
      {
        body.InverseMass = 1.0;
        body.MaxAcceleration = acceleration;
        if (b.contains("velocity"))
        {
          body.Velocity = vector3(b["velocity"], source, key + "/velocity");
        }
        if (b.contains("angular_velocity"))
        {
          body.AngularVelocity = vector3(b["angular_velocity"], source, key + "/angular_velocity");
        }
        if (b.contains("max_acceleration"))
        {
          body.MaxAcceleration =
            number(b["max_acceleration"], source, key + "/max_acceleration", 0.0);
        }
        if (b.contains("mass"))
        {
          body.InverseMass = 1.0 / number(b["mass"], source, key + "/mass", 1e-9);
        }
      }
    }
    all.add(body.Mesh->mesh().bounds());
    result.Bodies.push_back(body);
    result.Names.push_back(node.Name);
  }
  for (const auto& [name, found] : used)
  {
    if (!found)
    {
      throw Error(
        source, prefix + "bodies: no visible node with an object is named '" + name + "'");
    }
  }
  bool moving = false;
  for (const RigidBody& b : result.Bodies)
  {
    moving = moving || b.InverseMass > 0.0;
  }
  if (!moving)
  {
    throw Error(
      source, prefix + "bodies: no movable body (list nodes there to set them in motion)");
  }
  if (section.contains("world"))
  {
    const json& w = section["world"];
    if (!w.is_object() || !w.contains("min") || !w.contains("max"))
    {
      throw Error(source, prefix + "world: expected { \"min\": [..], \"max\": [..] }");
    }
    result.World.Min = vector3(w["min"], source, prefix + "world/min");
    result.World.Max = vector3(w["max"], source, prefix + "world/max");
  }
  else
  {
    result.World = all;
    const auto e = all.halfExtent();
    result.World.inflate(std::max({ e[0], e[1], e[2] }));
  }
  return result;
}
} // namespace parallax
