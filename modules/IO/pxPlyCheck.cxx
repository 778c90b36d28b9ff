// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxPlyCheck.h"

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <vector>

namespace parallax
{
namespace
{
int typeSize(const std::string& t)
{
  static const std::map<std::string, int> sizes = { { "char", 1 },
    { "uchar", 1 },
    { "int8", 1 },
    { "uint8", 1 },
    { "short", 2 },
    { "ushort", 2 },
    { "int16", 2 },
    { "uint16", 2 },
    { "int", 4 },
    { "uint", 4 },
    { "int32", 4 },
    { "uint32", 4 },
    { "float", 4 },
    { "float32", 4 },
    { "double", 8 },
    { "float64", 8 } };
  auto it = sizes.find(t);
  return it == sizes.end() ? 0 : it->second;
}
} // namespace

std::string checkPlyFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return "cannot be opened";
  }
  std::string line;
  if (!std::getline(in, line) || (line != "ply" && line != "ply\r"))
  {
    return "does not start with 'ply'";
  }
  std::string format;
  long long minimumBytes = 0;
  long long elementCount = 0;
  long long totalElements = 0; // ASCII: one line per element instance
  std::string element;
  std::set<std::string> vertexProperties;
  bool faceHasIndices = true;
  bool inElement = false;
  std::streamoff headerBytes = static_cast<std::streamoff>(line.size()) + 1;
  for (int n = 2; std::getline(in, line); ++n)
  {
    headerBytes += static_cast<std::streamoff>(line.size()) + 1;
    if (!line.empty() && line.back() == '\r')
    {
      line.pop_back();
    }
    if (n > 10000)
    {
      return "the header has no end_header line";
    }
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "format")
    {
      words >> format;
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
      {
        return "unknown format '" + format.substr(0, 32) + "'";
      }
    }
    else if (key == "element")
    {
      std::string name;
      if (!(words >> name >> elementCount) || elementCount < 0)
      {
        return "header line " + std::to_string(n) + ": bad element declaration";
      }
      element = name;
      totalElements += elementCount;
      if (name == "face" && elementCount > 0)
      {
        faceHasIndices = false;
      }
      inElement = true;
    }
    else if (key == "property")
    {
      if (!inElement)
      {
        return "header line " + std::to_string(n) + ": property outside an element";
      }
      std::string type;
      words >> type;
      if (type == "list")
      {
        std::string countType, itemType;
        words >> countType >> itemType;
        if (!typeSize(countType) || !typeSize(itemType))
        {
          return "header line " + std::to_string(n) + ": bad list property";
        }
        minimumBytes += elementCount * typeSize(countType);
        std::string name;
        words >> name;
        if (element == "face" && (name == "vertex_indices" || name == "vertex_index"))
        {
          faceHasIndices = true;
        }
      }
      else
      {
        if (!typeSize(type))
        {
          return "header line " + std::to_string(n) + ": unknown property type '" +
                 type.substr(0, 32) + "'";
        }
        minimumBytes += elementCount * typeSize(type);
        std::string name;
        words >> name;
        if (element == "vertex")
        {
          vertexProperties.insert(name);
        }
      }
    }
    else if (key == "end_header")
    {
      if (format.empty())
      {
        return "the header has no format line";
      }
      if (format == "ascii")
      {
        long long lines = 0;
        while (lines < totalElements && std::getline(in, line))
        {
          lines += line.find_first_not_of(" \t\r") != std::string::npos ? 1 : 0;
        }
        if (lines < totalElements)
        {
          return "the ASCII data is truncated (" + std::to_string(lines) +
                 " lines, the header declares " + std::to_string(totalElements) + " elements)";
        }
      }
      else
      {
        in.clear();
        in.seekg(0, std::ios::end);
        const long long dataBytes = static_cast<long long>(in.tellg() - headerBytes);
        if (dataBytes < minimumBytes)
        {
          return "the binary data is truncated (" + std::to_string(dataBytes) +
                 " bytes, the header needs at least " + std::to_string(minimumBytes) + ")";
        }
      }
      // VTK's PLY reader crashes on these instead of reporting them.
      if (!vertexProperties.count("x") || !vertexProperties.count("y") ||
          !vertexProperties.count("z"))
      {
        return "the vertex element lacks an x, y or z property";
      }
      if (!faceHasIndices)
      {
        return "the face element has no vertex_indices list";
      }
      return {};
    }
    else if (key != "comment" && key != "obj_info" && !key.empty())
    {
      return "header line " + std::to_string(n) + ": unexpected '" + key.substr(0, 32) + "'";
    }
  }
  return "the header has no end_header line";
}
} // namespace parallax
