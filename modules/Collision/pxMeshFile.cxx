// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxMeshFile.h"

#include "pxError.h"
#include "pxReaderRegistry.h"

#include <vtkCellArray.h>
#include <vtkDataObject.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

namespace parallax
{
namespace
{
[[noreturn]] void fail(const std::string& path, std::size_t line, const std::string& reason)
{
  throw Error(path, "line " + std::to_string(line) + ": " + reason);
}

bool parseDouble(const std::string& token, double& value)
{
  if (token.empty())
  {
    return false;
  }
  const char* begin = token.c_str();
  char* end = nullptr;
  errno = 0;
  value = std::strtod(begin, &end);
  return end == begin + token.size();
}

void addPolygon(TriangleMesh& mesh, const std::vector<int>& corners)
{
  for (std::size_t k = 1; k + 1 < corners.size(); ++k)
  {
    mesh.Triangles.push_back({ corners[0], corners[k], corners[k + 1] });
  }
}

/** Next line without comment ('#...'), trimmed; false at the end. */
bool nextContentLine(std::istream& in, std::string& line, std::size_t& number)
{
  while (std::getline(in, line))
  {
    ++number;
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

TriangleMesh readOff(const std::string& path, std::istream& in)
{
  TriangleMesh mesh;
  std::string line;
  std::size_t number = 0;
  if (!nextContentLine(in, line, number))
  {
    throw Error(path, "the file is empty");
  }
  std::istringstream head(line);
  std::string magic;
  head >> magic;
  if (magic != "OFF")
  {
    fail(path, number, "expected the OFF header, found '" + magic + "'");
  }
  long long nv = -1;
  long long nf = -1;
  long long ne = 0;
  if (!(head >> nv))
  {
    if (!nextContentLine(in, line, number))
    {
      fail(path, number, "missing the vertex and face counts");
    }
    head.clear();
    head.str(line);
    head >> nv;
  }
  if (!(head >> nf) || nv < 0 || nf < 0)
  {
    fail(path, number, "expected 'vertices faces edges' counts");
  }
  (void)ne;
  if (nv > 100000000 || nf > 100000000)
  {
    fail(path, number, "implausible counts");
  }
  mesh.Points.reserve(static_cast<std::size_t>(nv));
  for (long long i = 0; i < nv; ++i)
  {
    if (!nextContentLine(in, line, number))
    {
      throw Error(path,
        "truncated: " + std::to_string(nv) + " vertices announced, " + std::to_string(i) +
          " found");
    }
    std::istringstream row(line);
    std::string a;
    std::string b;
    std::string c;
    row >> a >> b >> c;
    std::array<double, 3> p{};
    if (!parseDouble(a, p[0]) || !parseDouble(b, p[1]) || !parseDouble(c, p[2]))
    {
      fail(path, number, "expected three coordinates");
    }
    mesh.Points.push_back(p);
  }
  for (long long i = 0; i < nf; ++i)
  {
    if (!nextContentLine(in, line, number))
    {
      throw Error(path,
        "truncated: " + std::to_string(nf) + " faces announced, " + std::to_string(i) + " found");
    }
    std::istringstream row(line);
    int count = 0;
    if (!(row >> count) || count < 3)
    {
      fail(path, number, "expected a face with at least 3 corners");
    }
    std::vector<int> corners(static_cast<std::size_t>(count));
    for (auto& v : corners)
    {
      if (!(row >> v))
      {
        fail(path, number, "face has fewer corners than its count");
      }
    }
    addPolygon(mesh, corners);
  }
  return mesh;
}

TriangleMesh readObj(const std::string& path, std::istream& in)
{
  TriangleMesh mesh;
  std::string line;
  std::size_t number = 0;
  while (nextContentLine(in, line, number))
  {
    std::istringstream row(line);
    std::string key;
    row >> key;
    if (key == "v")
    {
      std::string a;
      std::string b;
      std::string c;
      row >> a >> b >> c;
      std::array<double, 3> p{};
      if (!parseDouble(a, p[0]) || !parseDouble(b, p[1]) || !parseDouble(c, p[2]))
      {
        fail(path, number, "expected three coordinates after 'v'");
      }
      mesh.Points.push_back(p);
    }
    else if (key == "f")
    {
      std::vector<int> corners;
      std::string token;
      while (row >> token)
      {
        const std::string first = token.substr(0, token.find('/'));
        char* end = nullptr;
        const long value = std::strtol(first.c_str(), &end, 10);
        if (first.empty() || *end != '\0' || value == 0)
        {
          fail(path, number, "bad face index '" + token + "'");
        }
        const long n = static_cast<long>(mesh.Points.size());
        const long index = value > 0 ? value - 1 : n + value;
        if (index < 0 || index >= n)
        {
          fail(path, number, "face index " + std::to_string(value) + " out of range");
        }
        corners.push_back(static_cast<int>(index));
      }
      if (corners.size() < 3)
      {
        fail(path, number, "a face needs at least 3 corners");
      }
      addPolygon(mesh, corners);
    }
  }
  return mesh;
}
} // namespace

TriangleMesh meshFromPolyData(vtkPolyData* polyData)
{
  TriangleMesh mesh;
  if (!polyData)
  {
    return mesh;
  }
  const vtkIdType n = polyData->GetNumberOfPoints();
  mesh.Points.resize(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    polyData->GetPoint(i, mesh.Points[static_cast<std::size_t>(i)].data());
  }
  vtkNew<vtkIdList> ids;
  auto polys = polyData->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(ids);)
  {
    std::vector<int> corners;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      corners.push_back(static_cast<int>(ids->GetId(k)));
    }
    addPolygon(mesh, corners);
  }
  auto strips = polyData->GetStrips();
  for (strips->InitTraversal(); strips->GetNextCell(ids);)
  {
    for (vtkIdType k = 0; k + 2 < ids->GetNumberOfIds(); ++k)
    {
      const int a = static_cast<int>(ids->GetId(k));
      const int b = static_cast<int>(ids->GetId(k + 1));
      const int c = static_cast<int>(ids->GetId(k + 2));
      if (k % 2 == 0)
      {
        mesh.Triangles.push_back({ a, b, c });
      }
      else
      {
        mesh.Triangles.push_back({ b, a, c });
      }
    }
  }
  return mesh;
}

TriangleMesh readTriangleMesh(const std::string& path)
{
  struct stat info
  {
  };
  if (::stat(path.c_str(), &info) != 0)
  {
    throw Error(path, "no such file");
  }
  if (S_ISDIR(info.st_mode))
  {
    throw Error(path, "is a folder, not a mesh file");
  }
  const std::string ext = ReaderRegistry::extensionOf(path);
  TriangleMesh mesh;
  if (ext == ".off" || ext == ".obj")
  {
    std::ifstream in(path);
    if (!in)
    {
      throw Error(path, "cannot open the file for reading");
    }
    mesh = ext == ".off" ? readOff(path, in) : readObj(path, in);
  }
  else
  {
    vtkSmartPointer<vtkDataObject> data = ReaderRegistry::instance().read(path);
    auto* polyData = vtkPolyData::SafeDownCast(data);
    if (!polyData)
    {
      throw Error(path, "not a surface mesh (" + std::string(data->GetClassName()) + ")");
    }
    mesh = meshFromPolyData(polyData);
  }
  mesh.validate(path);
  return mesh;
}
} // namespace parallax
