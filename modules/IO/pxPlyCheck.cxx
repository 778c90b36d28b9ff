// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxPlyCheck.h"

#include <algorithm>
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

// One property of an element: a fixed-size value, or a list (count type, item size).
struct Property
{
  int Size = 0;
  bool List = false;
  int CountSize = 0;
  bool CountSigned = false;
  int ItemSize = 0;
};

struct Element
{
  long long Count = 0;
  std::vector<Property> Properties;
};

// Reads the binary body in 1 MiB chunks, so walking millions of list counts stays cheap.
class ChunkReader
{
public:
  explicit ChunkReader(std::ifstream& in)
    : In(in)
  {
  }
  /** Skip n bytes; false when the file ends first. */
  bool skip(long long n)
  {
    while (n > 0)
    {
      if (this->Pos == this->End && !this->fill())
      {
        return false;
      }
      const long long step = std::min<long long>(n, this->End - this->Pos);
      this->Pos += static_cast<std::size_t>(step);
      n -= step;
    }
    return true;
  }
  /** Read n (<= 8) bytes into out; false when the file ends first. */
  bool read(unsigned char* out, int n)
  {
    for (int i = 0; i < n; ++i)
    {
      if (this->Pos == this->End && !this->fill())
      {
        return false;
      }
      out[i] = static_cast<unsigned char>(this->Buffer[this->Pos++]);
    }
    return true;
  }

private:
  bool fill()
  {
    this->In.read(this->Buffer.data(), static_cast<std::streamsize>(this->Buffer.size()));
    this->Pos = 0;
    this->End = static_cast<std::size_t>(this->In.gcount());
    return this->End > 0;
  }
  std::ifstream& In;
  std::vector<char> Buffer = std::vector<char>(1 << 20);
  std::size_t Pos = 0;
  std::size_t End = 0;
};

// The number of bytes the binary body needs, walking every list count; -1 when the file ends
// first (then `where` says in which element), -2 for a negative list count.
long long binaryBodyBytes(std::ifstream& in,
  const std::vector<std::pair<std::string, Element>>& elements,
  bool bigEndian,
  std::string& where)
{
  ChunkReader reader(in);
  long long total = 0;
  for (const auto& [name, element] : elements)
  {
    bool hasList = false;
    long long rowBytes = 0;
    for (const Property& p : element.Properties)
    {
      hasList = hasList || p.List;
      rowBytes += p.Size;
    }
    if (!hasList)
    {
      if (!reader.skip(element.Count * rowBytes))
      {
        where = "element '" + name + "'";
        return -1;
      }
      total += element.Count * rowBytes;
      continue;
    }
    for (long long i = 0; i < element.Count; ++i)
    {
      for (const Property& p : element.Properties)
      {
        if (!p.List)
        {
          if (!reader.skip(p.Size))
          {
            where = "element '" + name + "' " + std::to_string(i);
            return -1;
          }
          total += p.Size;
          continue;
        }
        unsigned char bytes[4] = { 0, 0, 0, 0 };
        if (!reader.read(bytes, p.CountSize))
        {
          where = "element '" + name + "' " + std::to_string(i);
          return -1;
        }
        unsigned long long value = 0;
        for (int b = 0; b < p.CountSize; ++b)
        {
          const int shift = 8 * (bigEndian ? p.CountSize - 1 - b : b);
          value |= static_cast<unsigned long long>(bytes[b]) << shift;
        }
        long long count = static_cast<long long>(value);
        if (p.CountSigned && (value >> (8 * p.CountSize - 1)) != 0)
        {
          count -= 1LL << (8 * p.CountSize);
        }
        if (count < 0)
        {
          where = "element '" + name + "' " + std::to_string(i);
          return -2;
        }
        if (!reader.skip(count * p.ItemSize))
        {
          where = "element '" + name + "' " + std::to_string(i);
          return -1;
        }
        total += p.CountSize + count * p.ItemSize;
      }
    }
  }
  return total;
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
  std::vector<std::pair<std::string, Element>> elements;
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
      elements.push_back({ name, Element{ elementCount, {} } });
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
        Property list;
        list.List = true;
        list.CountSize = typeSize(countType);
        list.CountSigned = countType == "char" || countType == "int8" || countType == "short" ||
                           countType == "int16" || countType == "int" || countType == "int32";
        list.ItemSize = typeSize(itemType);
        if (countType == "float" || countType == "float32" || countType == "double" ||
            countType == "float64")
        {
          return "header line " + std::to_string(n) + ": a list count must be an integer type";
        }
        elements.back().second.Properties.push_back(list);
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
        Property fixed;
        fixed.Size = typeSize(type);
        elements.back().second.Properties.push_back(fixed);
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
        // Lists make the exact size known only by walking their counts; vtkPLYReader frees
        // twice on a body a few bytes short, so every count is checked before it runs.
        in.seekg(headerBytes);
        std::string where;
        const long long needed =
          binaryBodyBytes(in, elements, format == "binary_big_endian", where);
        if (needed == -1)
        {
          return "the binary data is truncated: the file ends inside " + where + " (" +
                 std::to_string(dataBytes) + " data bytes)";
        }
        if (needed == -2)
        {
          return "negative list count in " + where;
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
