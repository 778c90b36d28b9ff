// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxExplorationSection.h"

#include "pxError.h"
#include "pxScene.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <set>

namespace parallax
{
namespace
{
using json = nlohmann::json;

class SectionReader
{
public:
  explicit SectionReader(std::string where)
    : Where(std::move(where))
  {
  }

  [[noreturn]] void fail(const std::string& key, const std::string& what) const
  {
    throw Error(this->Where, (key.empty() ? std::string() : "\"" + key + "\": ") + what);
  }

  double number(const json& v, const std::string& key) const
  {
    if (!v.is_number() || !std::isfinite(v.get<double>()))
    {
      this->fail(key, "must be a finite number");
    }
    return v.get<double>();
  }

  std::string string(const json& v, const std::string& key) const
  {
    if (!v.is_string())
    {
      this->fail(key, "must be a string");
    }
    return v.get<std::string>();
  }

  bool boolean(const json& v, const std::string& key) const
  {
    if (!v.is_boolean())
    {
      this->fail(key, "must be true or false");
    }
    return v.get<bool>();
  }

  template<std::size_t N>
  std::array<double, N> numbers(const json& v, const std::string& key) const
  {
    if (!v.is_array() || v.size() != N)
    {
      this->fail(key, "must be an array of " + std::to_string(N) + " numbers");
    }
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i)
    {
      out[i] = this->number(v[i], key);
    }
    return out;
  }

  std::string Where;
};
} // namespace

bool ExplorationSection::empty() const
{
  return this->ColorBy.empty() && !this->Volume && this->Slices.empty();
}

ExplorationView ExplorationSection::view() const
{
  ExplorationView v;
  v.ColorBy = this->ColorBy;
  v.ColorMap = this->ColorMap;
  v.Range = this->RangeOverTime ? std::nullopt : this->Range;
  v.LogScale = this->LogScale;
  v.ScalarBar = this->ScalarBar;
  v.Volume = this->Volume;
  v.VolumePreset = this->VolumePreset;
  v.Transfer = this->Transfer;
  for (const SliceSpec& s : this->Slices)
  {
    v.Slices.push_back(s.toString());
  }
  v.WindowLevel = this->WindowLevel;
  return v;
}

std::string ExplorationSection::toJson() const
{
  json j = json::object();
  if (!this->ColorBy.empty())
  {
    j["color_by"] = this->ColorBy;
  }
  if (!this->ColorMap.empty())
  {
    j["colormap"] = this->ColorMap;
  }
  if (this->RangeOverTime)
  {
    j["range"] = "over_time";
  }
  else if (this->Range)
  {
    j["range"] = { (*this->Range)[0], (*this->Range)[1] };
  }
  if (this->LogScale)
  {
    j["log"] = true;
  }
  if (!this->ScalarBar)
  {
    j["scalar_bar"] = false;
  }
  if (this->Volume)
  {
    j["volume"] = true;
  }
  if (!this->VolumePreset.empty())
  {
    j["volume_preset"] = this->VolumePreset;
  }
  if (this->Transfer)
  {
    json colors = json::array(), opacities = json::array();
    for (const auto& c : this->Transfer->Colors)
    {
      colors.push_back({ c[0], c[1], c[2], c[3] });
    }
    for (const auto& o : this->Transfer->Opacities)
    {
      opacities.push_back({ o[0], o[1] });
    }
    j["transfer_function"] = { { "colors", colors }, { "opacities", opacities } };
  }
  if (!this->Slices.empty())
  {
    json slices = json::array();
    for (const SliceSpec& s : this->Slices)
    {
      if (s.Oblique)
      {
        slices.push_back({ { "origin", { s.Origin[0], s.Origin[1], s.Origin[2] } },
          { "normal", { s.Normal[0], s.Normal[1], s.Normal[2] } } });
      }
      else
      {
        slices.push_back(
          { { "axis", std::string(1, char('x' + s.Axis)) }, { "position", s.Position } });
      }
    }
    j["slices"] = slices;
  }
  if (this->WindowLevel)
  {
    j["window"] = (*this->WindowLevel)[0];
    j["level"] = (*this->WindowLevel)[1];
  }
  return j.dump();
}

ExplorationSection ExplorationSection::fromJson(const std::string& text, const std::string& where)
{
  json j;
  try
  {
    j = json::parse(text);
  }
  catch (const json::exception&)
  {
    throw Error(where, "the exploration section is not valid JSON");
  }
  const SectionReader r(where);
  if (!j.is_object())
  {
    r.fail("", "the exploration section must be an object");
  }
  static const std::set<std::string> keys = { "color_by",
    "colormap",
    "range",
    "log",
    "scalar_bar",
    "volume",
    "volume_preset",
    "transfer_function",
    "slices",
    "window",
    "level" };
  for (auto it = j.begin(); it != j.end(); ++it)
  {
    if (!keys.count(it.key()))
    {
      std::string list;
      for (const auto& k : keys)
      {
        list += (list.empty() ? "" : ", ") + k;
      }
      r.fail(it.key(), "unknown key (expected one of: " + list + ")");
    }
  }
  ExplorationSection s;
  if (j.contains("color_by"))
  {
    s.ColorBy = r.string(j["color_by"], "color_by");
  }
  if (j.contains("colormap"))
  {
    s.ColorMap = r.string(j["colormap"], "colormap");
  }
  if (j.contains("range") && j["range"].is_string())
  {
    if (j["range"].get<std::string>() != "over_time")
    {
      r.fail("range", "must be [min, max] or \"over_time\"");
    }
    if (!j.contains("color_by"))
    {
      r.fail("range", "\"over_time\" needs \"color_by\" (the array whose range is taken)");
    }
    s.RangeOverTime = true;
  }
  else if (j.contains("range"))
  {
    s.Range = r.numbers<2>(j["range"], "range");
    if (!((*s.Range)[0] < (*s.Range)[1]))
    {
      r.fail("range", "the minimum must be below the maximum");
    }
  }
  if (j.contains("log"))
  {
    s.LogScale = r.boolean(j["log"], "log");
  }
  if (j.contains("scalar_bar"))
  {
    s.ScalarBar = r.boolean(j["scalar_bar"], "scalar_bar");
  }
  if (j.contains("volume"))
  {
    s.Volume = r.boolean(j["volume"], "volume");
  }
  if (j.contains("volume_preset"))
  {
    s.VolumePreset = r.string(j["volume_preset"], "volume_preset");
    if (!s.VolumePreset.empty() && s.VolumePreset != "auto")
    {
      try
      {
        TransferFunctionPreset::preset(s.VolumePreset);
      }
      catch (const Error& e)
      {
        r.fail("volume_preset", e.reason());
      }
    }
  }
  if (j.contains("transfer_function"))
  {
    const json& tf = j["transfer_function"];
    if (!tf.is_object() || !tf.contains("colors") || !tf.contains("opacities") ||
        !tf["colors"].is_array() || !tf["opacities"].is_array())
    {
      r.fail("transfer_function", "must be an object with \"colors\" and \"opacities\" arrays");
    }
    TransferFunctionPreset f;
    f.Name = "custom";
    for (const json& c : tf["colors"])
    {
      f.Colors.push_back(r.numbers<4>(c, "transfer_function/colors"));
    }
    for (const json& o : tf["opacities"])
    {
      f.Opacities.push_back(r.numbers<2>(o, "transfer_function/opacities"));
    }
    f.validate(where + ": \"transfer_function\"");
    s.Transfer = f.absolute({ 0.0, 1.0 });
  }
  if (j.contains("slices"))
  {
    const json& slices = j["slices"];
    if (!slices.is_array())
    {
      r.fail("slices", "must be an array of planes");
    }
    for (std::size_t i = 0; i < slices.size(); ++i)
    {
      const json& p = slices[i];
      const std::string key = "slices/" + std::to_string(i);
      SliceSpec slice;
      if (p.is_object() && p.contains("axis") && p.contains("position") && p.size() == 2)
      {
        const std::string axis = r.string(p["axis"], key + "/axis");
        if (axis != "x" && axis != "y" && axis != "z")
        {
          r.fail(key + "/axis", "must be \"x\", \"y\" or \"z\"");
        }
        slice.Axis = axis[0] - 'x';
        slice.Position = r.number(p["position"], key + "/position");
      }
      else if (p.is_object() && p.contains("origin") && p.contains("normal") && p.size() == 2)
      {
        slice.Oblique = true;
        slice.Origin = r.numbers<3>(p["origin"], key + "/origin");
        slice.Normal = r.numbers<3>(p["normal"], key + "/normal");
        if (slice.Normal[0] == 0.0 && slice.Normal[1] == 0.0 && slice.Normal[2] == 0.0)
        {
          r.fail(key + "/normal", "must not be zero");
        }
      }
      else
      {
        r.fail(key,
          "must be {\"axis\": \"x|y|z\", \"position\": P} or {\"origin\": [x, y, z], "
          "\"normal\": [x, y, z]}");
      }
      s.Slices.push_back(slice);
    }
  }
  if (j.contains("window") != j.contains("level"))
  {
    r.fail(j.contains("window") ? "window" : "level", "\"window\" and \"level\" go together");
  }
  if (j.contains("window"))
  {
    s.WindowLevel =
      std::array<double, 2>{ r.number(j["window"], "window"), r.number(j["level"], "level") };
    if (!((*s.WindowLevel)[0] > 0.0))
    {
      r.fail("window", "must be positive");
    }
  }
  return s;
}

ExplorationSection ExplorationSection::of(const Node& node)
{
  auto it = node.Sections.find(Key);
  if (it == node.Sections.end())
  {
    return {};
  }
  return fromJson(it->second, "'" + node.Name + "' exploration");
}

bool ExplorationSection::operator==(const ExplorationSection& o) const
{
  return this->toJson() == o.toJson();
}
} // namespace parallax
