// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxSceneFile.h"

#include "pxFilterRegistry.h"

#include "pxAtomicFile.h"
#include "pxError.h"
#include "pxProceduralSources.h"
#include "pxScene.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace parallax
{
namespace
{
using json = nlohmann::json;

// Top-level sections that later parts of Parallax own; kept verbatim on load and save.
const std::set<std::string> reservedSections = { "display",
  "head_pose",
  "motion_capture",
  "sounds",
  "extensions" };

// Per-node sections that other modules own (Node::Sections); objects kept verbatim.
const std::set<std::string> nodeSections = { "exploration" };

/** Reads one JSON value with its JSON pointer, throwing errors that name both. */
class Reader
{
public:
  Reader(const std::string& source)
    : Source(source)
  {
  }

  [[noreturn]] void fail(const std::string& pointer, const std::string& what) const
  {
    throw Error(this->Source, "at " + (pointer.empty() ? std::string("/") : pointer) + ": " + what);
  }

  void allowKeys(const json& obj,
    const std::string& pointer,
    const std::set<std::string>& keys) const
  {
    if (!obj.is_object())
    {
      this->fail(pointer, "must be an object");
    }
    for (auto it = obj.begin(); it != obj.end(); ++it)
    {
      if (!keys.count(it.key()))
      {
        std::string list;
        for (const auto& k : keys)
        {
          list += (list.empty() ? "" : ", ") + k;
        }
        this->fail(pointer + "/" + it.key(), "unknown key (expected one of: " + list + ")");
      }
    }
  }

  double number(const json& v,
    const std::string& pointer,
    double lo = -HUGE_VAL,
    double hi = HUGE_VAL) const
  {
    if (!v.is_number())
    {
      this->fail(pointer, "must be a number");
    }
    const double d = v.get<double>();
    if (!std::isfinite(d))
    {
      this->fail(pointer, "must be finite");
    }
    if (d < lo || d > hi)
    {
      std::ostringstream msg;
      msg << "must be between " << lo << " and " << hi << " (is " << d << ")";
      if (hi == HUGE_VAL)
      {
        msg.str("");
        msg << "must be at least " << lo << " (is " << d << ")";
      }
      this->fail(pointer, msg.str());
    }
    return d;
  }

  std::vector<double> numbers(const json& v, const std::string& pointer, std::size_t count) const
  {
    if (!v.is_array() || (count && v.size() != count))
    {
      this->fail(pointer, "must be an array of " + std::to_string(count) + " numbers");
    }
    std::vector<double> out;
    for (std::size_t i = 0; i < v.size(); ++i)
    {
      out.push_back(this->number(v[i], pointer + "/" + std::to_string(i)));
    }
    return out;
  }

  Vec3 vec3(const json& v, const std::string& pointer) const
  {
    const auto n = this->numbers(v, pointer, 3);
    return { n[0], n[1], n[2] };
  }

  std::array<double, 3> color(const json& v, const std::string& pointer) const
  {
    if (v.is_string())
    {
      const std::string s = v.get<std::string>();
      unsigned r, g, b;
      if (s.size() == 7 && s[0] == '#' && std::sscanf(s.c_str() + 1, "%2x%2x%2x", &r, &g, &b) == 3)
      {
        return { r / 255.0, g / 255.0, b / 255.0 };
      }
      this->fail(pointer, "must be \"#rrggbb\" or [r, g, b] with components in 0..1");
    }
    const auto c = this->numbers(v, pointer, 3);
    for (int i = 0; i < 3; ++i)
    {
      this->number(v[i], pointer + "/" + std::to_string(i), 0.0, 1.0);
    }
    return { c[0], c[1], c[2] };
  }

  std::string string(const json& v, const std::string& pointer) const
  {
    if (!v.is_string())
    {
      this->fail(pointer, "must be a string");
    }
    return v.get<std::string>();
  }

  bool boolean(const json& v, const std::string& pointer) const
  {
    if (!v.is_boolean())
    {
      this->fail(pointer, "must be true or false");
    }
    return v.get<bool>();
  }

  std::string Source;
  std::string BaseDir; ///< the scene's folder (described sources resolve files against it)
};

TransformSpec readTransform(const Reader& r, const json& j, const std::string& p)
{
  r.allowKeys(j, p, { "translate", "rotate", "scale", "matrix" });
  TransformSpec t;
  if (j.contains("matrix"))
  {
    if (j.contains("translate") || j.contains("rotate") || j.contains("scale"))
    {
      r.fail(p, "give either \"matrix\" or translate/rotate/scale, not both");
    }
    const auto m = r.numbers(j["matrix"], p + "/matrix", 16);
    std::array<double, 16> a{};
    std::copy(m.begin(), m.end(), a.begin());
    t.Matrix = Transform(a);
    if (std::abs(Transform(a)(3, 3)) == 0.0)
    {
      r.fail(p + "/matrix", "the last element (w) must not be 0");
    }
    return t;
  }
  if (j.contains("translate"))
  {
    t.Translate = r.vec3(j["translate"], p + "/translate");
  }
  if (j.contains("rotate"))
  {
    t.Rotate = r.vec3(j["rotate"], p + "/rotate");
  }
  if (j.contains("scale"))
  {
    if (j["scale"].is_number())
    {
      const double s = r.number(j["scale"], p + "/scale");
      t.Scale = { s, s, s };
    }
    else
    {
      t.Scale = r.vec3(j["scale"], p + "/scale");
    }
    for (int i = 0; i < 3; ++i)
    {
      if (t.Scale[i] == 0.0)
      {
        r.fail(p + "/scale", "a scale factor of 0 makes the object vanish and is not allowed");
      }
    }
  }
  return t;
}

Material readMaterial(const Reader& r, const json& j, const std::string& p)
{
  r.allowKeys(j,
    p,
    { "color",
      "opacity",
      "representation",
      "specular",
      "specular_power",
      "point_size",
      "line_width",
      "scalar_coloring" });
  Material m;
  if (j.contains("color"))
  {
    m.Color = r.color(j["color"], p + "/color");
  }
  if (j.contains("opacity"))
  {
    m.Opacity = r.number(j["opacity"], p + "/opacity", 0.0, 1.0);
  }
  if (j.contains("representation"))
  {
    const std::string s = r.string(j["representation"], p + "/representation");
    if (!parseRepresentation(s, m.Style))
    {
      r.fail(p + "/representation",
        "unknown representation '" + s +
          "' (expected points, wireframe, surface or surface_with_edges)");
    }
  }
  if (j.contains("specular"))
  {
    m.Specular = r.number(j["specular"], p + "/specular", 0.0, 1.0);
  }
  if (j.contains("specular_power"))
  {
    m.SpecularPower = r.number(j["specular_power"], p + "/specular_power", 0.0, 128.0);
  }
  if (j.contains("point_size"))
  {
    m.PointSize = r.number(j["point_size"], p + "/point_size", 0.1, 100.0);
  }
  if (j.contains("line_width"))
  {
    m.LineWidth = r.number(j["line_width"], p + "/line_width", 0.1, 100.0);
  }
  if (j.contains("scalar_coloring"))
  {
    m.ScalarColoring = r.boolean(j["scalar_coloring"], p + "/scalar_coloring");
  }
  return m;
}

ObjectSpec readObject(const Reader& r, const json& j, const std::string& p, int depth = 0);

ObjectSpec readFilterObject(const Reader& r, const json& j, const std::string& p, int depth)
{
  r.allowKeys(j, p, { "filter", "input", "params" });
  ObjectSpec o;
  o.Type = ObjectSpec::Kind::Filter;
  o.Filter = r.string(j["filter"], p + "/filter");
  const FilterRegistry& filters = FilterRegistry::instance();
  const FilterEntry* entry = filters.find(o.Filter);
  if (!entry)
  {
    r.fail(p + "/filter", filters.validate(o.Filter, {}));
  }
  if (!j.contains("input"))
  {
    r.fail(p, "a filter needs an \"input\" object (a file, a source or another filter)");
  }
  if (depth > 32)
  {
    r.fail(p + "/input", "filters are nested more than 32 deep");
  }
  if (j.contains("params"))
  {
    const json& params = j["params"];
    if (!params.is_object())
    {
      r.fail(p + "/params", "must be an object");
    }
    for (auto it = params.begin(); it != params.end(); ++it)
    {
      const std::string pp = p + "/params/" + it.key();
      const FilterProperty* property = entry->property(it.key());
      if (property && (property->Kind == FilterProperty::Type::Text ||
                        property->Kind == FilterProperty::Type::Choice))
      {
        o.FilterParams.Strings[it.key()] = r.string(*it, pp);
      }
      else if (it->is_boolean())
      {
        o.FilterParams.Numbers[it.key()] = { it->get<bool>() ? 1.0 : 0.0 };
      }
      else
      {
        o.FilterParams.Numbers[it.key()] =
          it->is_number() ? std::vector<double>{ r.number(*it, pp) } : r.numbers(*it, pp, 0);
      }
    }
  }
  const std::string problem = filters.validate(o.Filter, o.FilterParams);
  if (!problem.empty())
  {
    r.fail(p + "/params", problem);
  }
  o.Inputs.push_back(readObject(r, j["input"], p + "/input", depth + 1));
  return o;
}

ObjectSpec readObject(const Reader& r, const json& j, const std::string& p, int depth)
{
  if (j.is_object() && j.contains("filter"))
  {
    return readFilterObject(r, j, p, depth);
  }
  for (const auto& described : ProceduralSources::described())
  {
    if (j.is_object() && j.contains(described.Key))
    {
      r.allowKeys(j, p, { described.Key });
      ObjectSpec o;
      o.Type = ObjectSpec::Kind::Source;
      o.Source = described.Key;
      o.Description = j[described.Key].dump();
      try
      {
        described.Validate(o.Description, r.Source, r.BaseDir);
      }
      catch (const Error& e)
      {
        r.fail(p + "/" + described.Key, e.reason());
      }
      return o;
    }
  }
  if (j.is_object() && j.contains("csg"))
  {
    r.fail(p + "/csg", "csg objects need Parallax::Modeling, which is not part of this build");
  }
  r.allowKeys(j, p, { "file", "source", "params", "filter", "input" });
  ObjectSpec o;
  if (j.contains("file") == j.contains("source"))
  {
    r.fail(p, "give exactly one of \"file\", \"source\" or \"filter\"");
  }
  if (j.contains("file"))
  {
    if (j.contains("params"))
    {
      r.fail(p + "/params", "only procedural sources take parameters");
    }
    o.Type = ObjectSpec::Kind::File;
    o.File = r.string(j["file"], p + "/file");
    if (o.File.empty())
    {
      r.fail(p + "/file", "must not be empty");
    }
    return o;
  }
  o.Type = ObjectSpec::Kind::Source;
  o.Source = r.string(j["source"], p + "/source");
  if (!ProceduralSources::find(o.Source))
  {
    std::string names;
    for (const auto& s : ProceduralSources::all())
    {
      names += (names.empty() ? "" : ", ") + s.Name;
    }
    r.fail(p + "/source", "unknown source '" + o.Source + "' (expected one of: " + names + ")");
  }
  if (j.contains("params"))
  {
    const json& params = j["params"];
    if (!params.is_object())
    {
      r.fail(p + "/params", "must be an object");
    }
    for (auto it = params.begin(); it != params.end(); ++it)
    {
      const std::string pp = p + "/params/" + it.key();
      o.Params[it.key()] =
        it->is_number() ? std::vector<double>{ r.number(*it, pp) } : r.numbers(*it, pp, 0);
    }
  }
  const std::string problem = ProceduralSources::validate(o.Source, o.Params);
  if (!problem.empty())
  {
    r.fail(p + "/params", problem);
  }
  return o;
}

void readNode(const Reader& r,
  Scene& scene,
  const json& j,
  const std::string& p,
  NodeId parent,
  int depth)
{
  if (depth > 256)
  {
    r.fail(p, "the scene graph is nested more than 256 levels deep");
  }
  std::set<std::string> nodeKeys = {
    "name", "visible", "transform", "object", "material", "children"
  };
  nodeKeys.insert(nodeSections.begin(), nodeSections.end());
  r.allowKeys(j, p, nodeKeys);
  Node node;
  if (!j.contains("name"))
  {
    r.fail(p, "a node needs a \"name\"");
  }
  node.Name = r.string(j["name"], p + "/name");
  if (j.contains("visible"))
  {
    node.Visible = r.boolean(j["visible"], p + "/visible");
  }
  if (j.contains("transform"))
  {
    node.Xform = readTransform(r, j["transform"], p + "/transform");
  }
  if (j.contains("object"))
  {
    node.Object = readObject(r, j["object"], p + "/object");
  }
  if (j.contains("material"))
  {
    node.Look = readMaterial(r, j["material"], p + "/material");
  }
  for (const auto& key : nodeSections)
  {
    if (j.contains(key))
    {
      if (!j[key].is_object())
      {
        r.fail(p + "/" + key, "must be an object");
      }
      node.Sections[key] = j[key].dump();
    }
  }
  const NodeId id = scene.add(std::move(node), parent);
  if (j.contains("children"))
  {
    const json& ch = j["children"];
    if (!ch.is_array())
    {
      r.fail(p + "/children", "must be an array of nodes");
    }
    for (std::size_t i = 0; i < ch.size(); ++i)
    {
      readNode(r, scene, ch[i], p + "/children/" + std::to_string(i), id, depth + 1);
    }
  }
}

json writeVec(const Vec3& v)
{
  return json::array({ v[0], v[1], v[2] });
}

json writeObject(const Scene& scene, const ObjectSpec& o, const std::string& targetDir)
{
  namespace fs = std::filesystem;
  json j = json::object();
  if (o.Type == ObjectSpec::Kind::File)
  {
    // Keep the file findable from the new location: write it relative to targetDir.
    const fs::path abs = scene.resolvePath(o.File);
    std::error_code ec;
    fs::path rel = targetDir.empty() ? abs : fs::relative(abs, fs::absolute(targetDir, ec), ec);
    j["file"] = (ec || rel.empty() ? abs : rel).generic_string();
  }
  else if (o.Type == ObjectSpec::Kind::Source && !o.Description.empty())
  {
    // Relative file names inside the description are rewritten for the new location.
    const ProceduralSources::DescribedSource* described =
      ProceduralSources::findDescribed(o.Source);
    std::string description = o.Description;
    if (described && described->Rebase && !targetDir.empty())
    {
      std::error_code ec;
      const fs::path from = fs::absolute(scene.BaseDir.empty() ? "." : scene.BaseDir, ec);
      const fs::path to = fs::absolute(targetDir, ec);
      if (!ec)
      {
        description = described->Rebase(
          description, from.lexically_normal().string(), to.lexically_normal().string());
      }
    }
    j[o.Source] = json::parse(description);
  }
  else if (o.Type == ObjectSpec::Kind::Source)
  {
    j["source"] = o.Source;
    if (!o.Params.empty())
    {
      json params = json::object();
      for (const auto& [k, v] : o.Params)
      {
        params[k] = v.size() == 1 ? json(v[0]) : json(v);
      }
      j["params"] = params;
    }
  }
  else if (o.Type == ObjectSpec::Kind::Filter)
  {
    j["filter"] = o.Filter;
    json params = json::object();
    const FilterEntry* entry = FilterRegistry::instance().find(o.Filter);
    for (const auto& [k, v] : o.FilterParams.Numbers)
    {
      const FilterProperty* property = entry ? entry->property(k) : nullptr;
      if (property && property->Kind == FilterProperty::Type::Boolean && v.size() == 1)
      {
        params[k] = v[0] != 0.0;
      }
      else
      {
        params[k] = v.size() == 1 ? json(v[0]) : json(v);
      }
    }
    for (const auto& [k, v] : o.FilterParams.Strings)
    {
      params[k] = v;
    }
    if (!params.empty())
    {
      j["params"] = params;
    }
    if (!o.Inputs.empty())
    {
      j["input"] = writeObject(scene, o.Inputs.front(), targetDir);
    }
  }
  return j;
}

json writeNode(const Scene& scene, NodeId id, const std::string& targetDir)
{
  namespace fs = std::filesystem;
  const Node& n = scene.at(id);
  json j;
  j["name"] = n.Name;
  if (!n.Visible)
  {
    j["visible"] = false;
  }
  if (n.Xform.Matrix)
  {
    j["transform"]["matrix"] = n.Xform.Matrix->rowMajor();
  }
  else
  {
    const TransformSpec identity;
    if (n.Xform.Translate != identity.Translate)
    {
      j["transform"]["translate"] = writeVec(n.Xform.Translate);
    }
    if (n.Xform.Rotate != identity.Rotate)
    {
      j["transform"]["rotate"] = writeVec(n.Xform.Rotate);
    }
    if (n.Xform.Scale != identity.Scale)
    {
      j["transform"]["scale"] = writeVec(n.Xform.Scale);
    }
  }
  if (n.Object.Type != ObjectSpec::Kind::None)
  {
    j["object"] = writeObject(scene, n.Object, targetDir);
  }
  if (n.Object.Type != ObjectSpec::Kind::None || !(n.Look == Material()))
  {
    const Material& m = n.Look;
    j["material"] = { { "color", m.Color },
      { "opacity", m.Opacity },
      { "representation", representationName(m.Style) },
      { "specular", m.Specular },
      { "specular_power", m.SpecularPower },
      { "point_size", m.PointSize },
      { "line_width", m.LineWidth },
      { "scalar_coloring", m.ScalarColoring } };
  }
  for (const auto& [key, text] : n.Sections)
  {
    j[key] = json::parse(text);
  }
  if (!n.Children.empty())
  {
    j["children"] = json::array();
    for (NodeId c : n.Children)
    {
      j["children"].push_back(writeNode(scene, c, targetDir));
    }
  }
  return j;
}
} // namespace

bool SceneFile::isSceneFile(const std::string& path)
{
  const std::string ext = Extension;
  if (path.size() < ext.size())
  {
    return false;
  }
  std::string tail = path.substr(path.size() - ext.size());
  for (char& c : tail)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return tail == ext;
}

Scene SceneFile::load(const std::string& path)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec))
  {
    throw Error(path, "no such file");
  }
  if (fs::is_directory(path, ec))
  {
    throw Error(path, "is a directory, not a scene file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    throw Error(path, "cannot be opened for reading");
  }
  std::ostringstream text;
  text << in.rdbuf();
  const fs::path abs = fs::absolute(path, ec);
  return parse(text.str(), path, abs.parent_path().string());
}

Scene SceneFile::parse(const std::string& text,
  const std::string& sourceName,
  const std::string& baseDir)
{
  json root;
  try
  {
    root = json::parse(text);
  }
  catch (const json::parse_error& e)
  {
    std::string what = e.what();
    const auto close = what.find("] ");
    throw Error(sourceName,
      "not valid JSON: " + (close == std::string::npos ? what : what.substr(close + 2)));
  }
  Reader r(sourceName);
  r.BaseDir = baseDir;
  if (!root.is_object())
  {
    r.fail("", "a scene file must be a JSON object");
  }
  std::set<std::string> keys = {
    "format", "version", "name", "units", "background", "camera", "nodes"
  };
  keys.insert(reservedSections.begin(), reservedSections.end());
  r.allowKeys(root, "", keys);
  if (!root.contains("format") || root["format"] != "parallax-scene")
  {
    r.fail("/format", "must be \"parallax-scene\" (is this a Parallax scene file?)");
  }
  if (!root.contains("version"))
  {
    r.fail("/version", "missing: the format version is required");
  }
  if (!root["version"].is_number_integer())
  {
    r.fail("/version", "must be an integer");
  }
  const int version = root["version"].get<int>();
  if (version < 1 || version > FormatVersion)
  {
    r.fail("/version",
      "version " + std::to_string(version) + " is not supported (this Parallax reads version " +
        std::to_string(FormatVersion) + (version > FormatVersion ? "; the file is newer)" : ")"));
  }

  Scene scene;
  scene.BaseDir = baseDir;
  if (root.contains("name"))
  {
    scene.Name = r.string(root["name"], "/name");
  }
  if (root.contains("units"))
  {
    try
    {
      scene.Units = parseLengthUnit(r.string(root["units"], "/units"));
    }
    catch (const Error& e)
    {
      r.fail("/units", e.reason());
    }
  }
  if (root.contains("background"))
  {
    const json& b = root["background"];
    if (b.is_array() || b.is_string())
    {
      scene.Back.Bottom = scene.Back.Top = r.color(b, "/background");
      scene.Back.Gradient = false;
    }
    else
    {
      r.allowKeys(b, "/background", { "top", "bottom" });
      if (b.contains("bottom"))
      {
        scene.Back.Bottom = r.color(b["bottom"], "/background/bottom");
      }
      scene.Back.Top = b.contains("top") ? r.color(b["top"], "/background/top") : scene.Back.Bottom;
      scene.Back.Gradient = scene.Back.Top != scene.Back.Bottom;
    }
  }
  if (root.contains("camera"))
  {
    const json& c = root["camera"];
    r.allowKeys(c, "/camera", { "position", "focal_point", "view_up", "view_angle" });
    CameraSpec cam;
    if (c.contains("position"))
    {
      cam.Position = r.vec3(c["position"], "/camera/position");
    }
    if (c.contains("focal_point"))
    {
      cam.FocalPoint = r.vec3(c["focal_point"], "/camera/focal_point");
    }
    if (c.contains("view_up"))
    {
      cam.ViewUp = r.vec3(c["view_up"], "/camera/view_up");
    }
    if (c.contains("view_angle"))
    {
      cam.ViewAngle = r.number(c["view_angle"], "/camera/view_angle", 1.0, 179.0);
    }
    if (cam.Position == cam.FocalPoint)
    {
      r.fail("/camera", "position and focal_point must differ");
    }
    scene.Camera = cam;
  }
  if (root.contains("nodes"))
  {
    const json& nodes = root["nodes"];
    if (!nodes.is_array())
    {
      r.fail("/nodes", "must be an array of nodes");
    }
    for (std::size_t i = 0; i < nodes.size(); ++i)
    {
      readNode(r, scene, nodes[i], "/nodes/" + std::to_string(i), NoNode, 0);
    }
  }
  for (const auto& key : reservedSections)
  {
    if (root.contains(key))
    {
      scene.Extensions[key] = root[key].dump();
    }
  }
  return scene;
}

std::string SceneFile::serialize(const Scene& scene, const std::string& targetDir)
{
  json root;
  root["format"] = "parallax-scene";
  root["version"] = FormatVersion;
  root["name"] = scene.Name;
  root["units"] = lengthUnitSymbol(scene.Units);
  if (scene.Back.Gradient)
  {
    root["background"] = { { "top", scene.Back.Top }, { "bottom", scene.Back.Bottom } };
  }
  else
  {
    root["background"] = scene.Back.Bottom;
  }
  if (scene.Camera)
  {
    const CameraSpec& c = *scene.Camera;
    root["camera"] = { { "position", writeVec(c.Position) },
      { "focal_point", writeVec(c.FocalPoint) },
      { "view_up", writeVec(c.ViewUp) },
      { "view_angle", c.ViewAngle } };
  }
  root["nodes"] = json::array();
  for (NodeId id : scene.roots())
  {
    root["nodes"].push_back(writeNode(scene, id, targetDir));
  }
  for (const auto& [key, text] : scene.Extensions)
  {
    root[key] = json::parse(text);
  }
  return root.dump(2) + "\n";
}

void SceneFile::save(const Scene& scene, const std::string& path)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path abs = fs::absolute(path, ec);
  writeTextAtomically(path, serialize(scene, abs.parent_path().string()));
}
} // namespace parallax
