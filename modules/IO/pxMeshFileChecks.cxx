// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxMeshFileChecks.h"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace parallax
{
namespace
{
// The next line that is neither empty nor a comment, without its comment; false at the end.
bool nextDataLine(std::istream& in, std::string& line, std::size_t& lineNumber)
{
  while (std::getline(in, line))
  {
    ++lineNumber;
    const auto hash = line.find('#');
    if (hash != std::string::npos)
    {
      line.erase(hash);
    }
    if (line.find_first_not_of(" \t\r") != std::string::npos)
    {
      return true;
    }
  }
  return false;
}
} // namespace

std::string checkStlFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return "cannot be opened";
  }
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  char header[84] = {};
  in.read(header, sizeof(header));
  const std::streamsize got = in.gcount();
  std::uint32_t triangles = 0;
  if (got == 84)
  {
    std::memcpy(&triangles, header + 80, 4); // little-endian on every platform we build for
  }
  const std::uintmax_t binarySize = 84 + 50 * static_cast<std::uintmax_t>(triangles);
  if (got == 84 && size >= binarySize && triangles > 0)
  {
    return ""; // a binary file (even one whose 80-byte header starts with "solid")
  }
  std::string start(header, static_cast<std::size_t>(got));
  const auto first = start.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && start.compare(first, 5, "solid") == 0)
  {
    // ASCII: the rest is vtkSTLReader's to check, but it needs at least one facet.
    in.clear();
    in.seekg(0);
    std::string word;
    while (in >> word)
    {
      if (word == "facet")
      {
        return "";
      }
    }
    return "an ASCII STL file ('solid ...') without any 'facet'";
  }
  if (got < 84)
  {
    return "too short for a binary STL file (" + std::to_string(size) +
           " bytes; the header and triangle count take 84) and not an ASCII one ('solid ...')";
  }
  std::ostringstream why;
  why << "a binary STL file announcing " << triangles << " triangles needs " << binarySize
      << " bytes, the file has " << size << " (truncated?)";
  return why.str();
}

std::string checkOffFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return "cannot be opened";
  }
  std::string line;
  std::size_t lineNumber = 0;
  if (!nextDataLine(in, line, lineNumber))
  {
    return "no OFF header";
  }
  std::istringstream head(line);
  std::string keyword;
  head >> keyword;
  const auto off = keyword.rfind("OFF");
  if (off == std::string::npos || off + 3 != keyword.size())
  {
    return "the first line is '" + line.substr(0, 40) + "', not an OFF header (OFF, COFF, NOFF...)";
  }
  if (keyword.find("4") != std::string::npos || keyword.find('n') == 0)
  {
    return ""; // 4-D or n-D OFF: OpenMesh decides
  }
  std::string rest;
  head >> rest;
  if (rest == "BINARY")
  {
    return ""; // binary OFF: OpenMesh checks it
  }
  std::istringstream countsLine(rest.empty() ? std::string() : line.substr(line.find(rest)));
  long long vertices = -1, faces = -1;
  if (!(countsLine >> vertices >> faces))
  {
    if (!nextDataLine(in, line, lineNumber))
    {
      return "the OFF header has no vertex and face counts";
    }
    std::istringstream counts(line);
    if (!(counts >> vertices >> faces))
    {
      return "line " + std::to_string(lineNumber) + ": expected the vertex and face counts, got '" +
             line.substr(0, 40) + "'";
    }
  }
  if (vertices < 0 || faces < 0)
  {
    return "negative vertex or face count in the header";
  }
  for (long long v = 0; v < vertices; ++v)
  {
    if (!nextDataLine(in, line, lineNumber))
    {
      return "the header announces " + std::to_string(vertices) +
             " vertices, the file ends after " + std::to_string(v) + " (truncated?)";
    }
  }
  for (long long f = 0; f < faces; ++f)
  {
    if (!nextDataLine(in, line, lineNumber))
    {
      return "the header announces " + std::to_string(faces) + " faces, the file ends after " +
             std::to_string(f) + " (truncated?)";
    }
    std::istringstream face(line);
    long long n = 0;
    if (!(face >> n) || n < 0)
    {
      return "line " + std::to_string(lineNumber) + ": a face must start with its vertex count";
    }
    for (long long i = 0; i < n; ++i)
    {
      long long index = -1;
      if (!(face >> index))
      {
        return "line " + std::to_string(lineNumber) + ": the face announces " + std::to_string(n) +
               " vertices but lists " + std::to_string(i);
      }
      if (index < 0 || index >= vertices)
      {
        return "line " + std::to_string(lineNumber) + ": vertex index " + std::to_string(index) +
               " outside 0.." + std::to_string(vertices - 1);
      }
    }
  }
  return "";
}
} // namespace parallax
