// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxMeshMeasures.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <cmath>
#include <map>
#include <unordered_map>
#include <vector>

namespace parallax
{
namespace
{
struct EdgeUse
{
  int Forward = 0;  // traversed from the smaller to the larger id
  int Backward = 0; // traversed the other way
};
} // namespace

MeshMeasures measureMesh(vtkPolyData* mesh)
{
  MeshMeasures m;
  if (!mesh || !mesh->GetPolys() || !mesh->GetPoints())
  {
    return m;
  }
  // Merge points by exact position.
  std::map<std::array<double, 3>, vtkIdType> byPosition;
  std::vector<vtkIdType> canonical(static_cast<size_t>(mesh->GetNumberOfPoints()));
  std::vector<std::array<double, 3>> positions;
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    std::array<double, 3> p;
    mesh->GetPoint(i, p.data());
    auto it = byPosition.emplace(p, static_cast<vtkIdType>(positions.size())).first;
    if (it->second == static_cast<vtkIdType>(positions.size()))
    {
      positions.push_back(p);
    }
    canonical[static_cast<size_t>(i)] = it->second;
  }

  std::unordered_map<unsigned long long, EdgeUse> edges;
  std::vector<char> used(positions.size(), 0);
  auto addEdge = [&](vtkIdType a, vtkIdType b)
  {
    const bool forward = a < b;
    const auto lo = static_cast<unsigned long long>(forward ? a : b);
    const auto hi = static_cast<unsigned long long>(forward ? b : a);
    EdgeUse& use = edges[(lo << 32) | hi];
    (forward ? use.Forward : use.Backward)++;
  };

  double volume6 = 0.0;
  double area2 = 0.0;
  auto iter = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
  {
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    iter->GetCurrentCell(n, ids);
    if (n < 3)
    {
      continue;
    }
    std::vector<vtkIdType> c(static_cast<size_t>(n));
    for (vtkIdType k = 0; k < n; ++k)
    {
      c[static_cast<size_t>(k)] = canonical[static_cast<size_t>(ids[k])];
      used[static_cast<size_t>(c[static_cast<size_t>(k)])] = 1;
    }
    for (size_t k = 0; k < c.size(); ++k)
    {
      addEdge(c[k], c[(k + 1) % c.size()]);
    }
    for (size_t k = 1; k + 1 < c.size(); ++k)
    {
      const auto& a = positions[static_cast<size_t>(c[0])];
      const auto& b = positions[static_cast<size_t>(c[k])];
      const auto& d = positions[static_cast<size_t>(c[k + 1])];
      const double ab[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
      const double ad[3] = { d[0] - a[0], d[1] - a[1], d[2] - a[2] };
      const double cr[3] = {
        ab[1] * ad[2] - ab[2] * ad[1], ab[2] * ad[0] - ab[0] * ad[2], ab[0] * ad[1] - ab[1] * ad[0]
      };
      area2 += std::sqrt(cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2]);
      // a . (b x d)
      volume6 += a[0] * (b[1] * d[2] - b[2] * d[1]) + a[1] * (b[2] * d[0] - b[0] * d[2]) +
                 a[2] * (b[0] * d[1] - b[1] * d[0]);
      ++m.Triangles;
    }
  }
  for (char u : used)
  {
    m.Points += u ? 1 : 0;
  }
  m.Edges = static_cast<vtkIdType>(edges.size());
  for (const auto& e : edges)
  {
    const int total = e.second.Forward + e.second.Backward;
    if (total == 1)
    {
      ++m.BoundaryEdges;
    }
    else if (total > 2)
    {
      ++m.NonManifoldEdges;
    }
    else if (e.second.Forward != 1)
    {
      ++m.InconsistentEdges;
    }
  }
  m.Area = area2 / 2.0;
  m.Volume = volume6 / 6.0;
  return m;
}
} // namespace parallax
