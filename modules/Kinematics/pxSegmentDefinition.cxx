// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxSegmentDefinition.h"

#include "pxCardanAngles.h"
#include "pxError.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace parallax
{
namespace
{
using nlohmann::json;

std::string requireString(const json& object,
  const char* key,
  const std::string& subject,
  const std::string& where)
{
  const auto it = object.find(key);
  if (it == object.end() || !it->is_string() || it->get<std::string>().empty())
  {
    throw Error(subject, where + "." + key + ": expected a non-empty string");
  }
  return it->get<std::string>();
}
} // namespace

SegmentSet SegmentSet::parse(const std::string& text, const std::string& subject)
{
  json root;
  try
  {
    root = json::parse(text);
  }
  catch (const json::exception& e)
  {
    throw Error(subject, std::string("not valid JSON: ") + e.what());
  }
  if (!root.is_object() || !root.contains("segments") || !root["segments"].is_array())
  {
    throw Error(subject, "expected an object with a \"segments\" array");
  }
  SegmentSet set;
  std::set<std::string> names;
  const json& segments = root["segments"];
  if (segments.empty())
  {
    throw Error(subject, "segments: the list is empty");
  }
  for (std::size_t s = 0; s < segments.size(); ++s)
  {
    const std::string where = "segments[" + std::to_string(s) + "]";
    const json& item = segments[s];
    if (!item.is_object())
    {
      throw Error(subject, where + ": expected an object");
    }
    SegmentDefinition def;
    def.Name = requireString(item, "name", subject, where);
    if (!names.insert(def.Name).second)
    {
      throw Error(subject, where + ".name: duplicate segment '" + def.Name + "'");
    }
    const auto markers = item.find("markers");
    if (markers == item.end() || !markers->is_array())
    {
      throw Error(subject, where + ".markers: expected an array of marker labels");
    }
    std::set<std::string> labels;
    for (const json& m : *markers)
    {
      if (!m.is_string() || m.get<std::string>().empty())
      {
        throw Error(subject, where + ".markers: expected non-empty strings");
      }
      if (!labels.insert(m.get<std::string>()).second)
      {
        throw Error(subject, where + ".markers: duplicate marker '" + m.get<std::string>() + "'");
      }
      def.Markers.push_back(m.get<std::string>());
    }
    if (def.Markers.size() < 3)
    {
      throw Error(subject,
        where + ".markers: a rigid segment needs at least 3 markers, got " +
          std::to_string(def.Markers.size()));
    }
    const auto weights = item.find("weights");
    if (weights != item.end() && !weights->is_null())
    {
      if (!weights->is_array() || weights->size() != def.Markers.size())
      {
        throw Error(subject,
          where + ".weights: expected " + std::to_string(def.Markers.size()) +
            " numbers (one per marker)");
      }
      for (const json& w : *weights)
      {
        if (!w.is_number() || !std::isfinite(w.get<double>()) || w.get<double>() < 0.0)
        {
          throw Error(subject, where + ".weights: expected non-negative numbers");
        }
        def.Weights.push_back(w.get<double>());
      }
    }
    else
    {
      def.Weights.assign(def.Markers.size(), 1.0);
    }
    set.Segments.push_back(std::move(def));
  }

  if (root.contains("joints"))
  {
    const json& joints = root["joints"];
    if (!joints.is_array())
    {
      throw Error(subject, "joints: expected an array");
    }
    for (std::size_t j = 0; j < joints.size(); ++j)
    {
      const std::string where = "joints[" + std::to_string(j) + "]";
      if (!joints[j].is_object())
      {
        throw Error(subject, where + ": expected an object");
      }
      JointDefinition joint;
      joint.Name = requireString(joints[j], "name", subject, where);
      joint.Proximal = requireString(joints[j], "proximal", subject, where);
      joint.Distal = requireString(joints[j], "distal", subject, where);
      if (joints[j].contains("sequence"))
      {
        joint.Sequence = requireString(joints[j], "sequence", subject, where);
      }
      for (const std::string* segment : { &joint.Proximal, &joint.Distal })
      {
        if (!names.count(*segment))
        {
          throw Error(subject, where + ": unknown segment '" + *segment + "'");
        }
      }
      try
      {
        CardanSequence::parse(joint.Sequence);
      }
      catch (const Error& e)
      {
        throw Error(subject, where + ".sequence: " + e.reason());
      }
      set.Joints.push_back(std::move(joint));
    }
  }
  return set;
}

SegmentSet SegmentSet::read(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    throw Error(path, "cannot open the segment definitions");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), path);
}

const SegmentDefinition* SegmentSet::find(const std::string& name) const
{
  for (const SegmentDefinition& s : this->Segments)
  {
    if (s.Name == name)
    {
      return &s;
    }
  }
  return nullptr;
}
} // namespace parallax
