// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkPxBSPTree.h"

#include "pxBSPTree.h"
#include "pxError.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolygon.h>

#include <chrono>

vtkStandardNewMacro(vtkPxBSPTree);

vtkPxBSPTree::vtkPxBSPTree()
  : Tree(new parallax::BSPTree)
{
}

vtkPxBSPTree::~vtkPxBSPTree() = default;

bool vtkPxBSPTree::BuildTree(vtkPolyData* input)
{
  this->ErrorMessage.clear();
  this->TriangleToCell.clear();
  const auto start = std::chrono::steady_clock::now();
  try
  {
    if (!input)
    {
      throw parallax::Error("BSP tree", "no input");
    }
    parallax::TriangleMesh mesh;
    mesh.Points.resize(static_cast<std::size_t>(input->GetNumberOfPoints()) * 3);
    for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
    {
      input->GetPoint(i, &mesh.Points[3 * static_cast<std::size_t>(i)]);
    }
    // Cell ids as vtkPolyData numbers them: verts, lines, polys, strips.
    const vtkIdType polyStart = input->GetNumberOfVerts() + input->GetNumberOfLines();
    vtkIdType npts = 0;
    const vtkIdType* pts = nullptr;
    vtkCellArray* polys = input->GetPolys();
    vtkIdType cell = polyStart;
    vtkNew<vtkPolygon> polygon;
    vtkNew<vtkIdList> triIds;
    for (polys->InitTraversal(); polys->GetNextCell(npts, pts); ++cell)
    {
      if (npts == 3)
      {
        mesh.Triangles.insert(mesh.Triangles.end(), { pts[0], pts[1], pts[2] });
        this->TriangleToCell.push_back(cell);
        continue;
      }
      if (npts < 3)
      {
        continue;
      }
      polygon->Initialize(static_cast<int>(npts), pts, input->GetPoints());
      triIds->Reset();
      polygon->Triangulate(triIds); // local indices, non-convex polygons too
      for (vtkIdType k = 0; k + 2 < triIds->GetNumberOfIds(); k += 3)
      {
        mesh.Triangles.insert(mesh.Triangles.end(),
          { pts[triIds->GetId(k)], pts[triIds->GetId(k + 1)], pts[triIds->GetId(k + 2)] });
        this->TriangleToCell.push_back(cell);
      }
    }
    vtkCellArray* strips = input->GetStrips();
    for (strips->InitTraversal(); strips->GetNextCell(npts, pts); ++cell)
    {
      for (vtkIdType k = 0; k + 2 < npts; ++k)
      {
        if (k % 2 == 0)
        {
          mesh.Triangles.insert(mesh.Triangles.end(), { pts[k], pts[k + 1], pts[k + 2] });
        }
        else
        {
          mesh.Triangles.insert(mesh.Triangles.end(), { pts[k + 1], pts[k], pts[k + 2] });
        }
        this->TriangleToCell.push_back(cell);
      }
    }
    if (mesh.Triangles.empty())
    {
      throw parallax::Error("BSP tree", "the input has no polygons");
    }
    parallax::BSPTree::Options options;
    options.Candidates = this->Candidates;
    options.SplitWeight = this->SplitWeight;
    options.FreePlanes = this->FreePlanes;
    options.ClusterBelow = this->ClusterBelow;
    options.SeparatorBelow = this->SeparatorBelow;
    options.PowerBelow = this->PowerBelow;
    options.PowerWeightSweeps = this->PowerWeightSweeps;
    options.Seed = this->Seed;
    options.Tolerance = this->Tolerance;
    this->Tree->build(mesh, options);
  }
  catch (const parallax::Error& e)
  {
    this->ErrorMessage = e.reason();
    *this->Tree = parallax::BSPTree();
    return false;
  }
  this->BuildSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  this->Modified();
  return true;
}

vtkIdType vtkPxBSPTree::GetNumberOfNodes() const
{
  return static_cast<vtkIdType>(this->Tree->nodes().size());
}

vtkIdType vtkPxBSPTree::GetNumberOfFragments() const
{
  return static_cast<vtkIdType>(this->Tree->nodeFragments().size());
}

vtkIdType vtkPxBSPTree::GetNumberOfInputPolygons() const
{
  return static_cast<vtkIdType>(this->Tree->numberOfInputPolygons());
}

vtkIdType vtkPxBSPTree::GetNumberOfSplitPolygons() const
{
  return static_cast<vtkIdType>(this->Tree->numberOfSplitPolygons());
}

int vtkPxBSPTree::GetDepth() const
{
  return this->Tree->depth();
}

vtkIdType vtkPxBSPTree::GetSourceCell(vtkIdType fragment) const
{
  const auto& f = this->Tree->fragments()[static_cast<std::size_t>(fragment)];
  return this->TriangleToCell[static_cast<std::size_t>(f.Source)];
}

void vtkPxBSPTree::BackToFront(const double eye[3], vtkIdList* fragments) const
{
  std::vector<std::uint32_t> order;
  this->Tree->backToFront(eye, order);
  fragments->SetNumberOfIds(static_cast<vtkIdType>(order.size()));
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    fragments->SetId(static_cast<vtkIdType>(i), order[i]);
  }
}

void vtkPxBSPTree::GetFragments(vtkPolyData* output) const
{
  const auto& tree = *this->Tree;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(tree.vertices().size()));
  for (std::size_t i = 0; i < tree.vertices().size(); ++i)
  {
    points->SetPoint(static_cast<vtkIdType>(i), tree.vertices()[i].data());
  }
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIdTypeArray> source;
  source->SetName("SourceCellId");
  std::vector<vtkIdType> ids;
  for (std::uint32_t f : tree.nodeFragments())
  {
    const auto& fr = tree.fragments()[f];
    ids.resize(fr.Count);
    for (std::uint32_t k = 0; k < fr.Count; ++k)
    {
      ids[k] = static_cast<vtkIdType>(fr.First + k);
    }
    polys->InsertNextCell(static_cast<vtkIdType>(fr.Count), ids.data());
    source->InsertNextValue(this->TriangleToCell[static_cast<std::size_t>(fr.Source)]);
  }
  output->Initialize();
  output->SetPoints(points);
  output->SetPolys(polys);
  output->GetCellData()->AddArray(source);
}

void vtkPxBSPTree::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Candidates: " << this->Candidates << "\n";
  os << indent << "SplitWeight: " << this->SplitWeight << "\n";
  os << indent << "FreePlanes: " << this->FreePlanes << "\n";
  os << indent << "ClusterBelow: " << this->ClusterBelow << "\n";
  os << indent << "SeparatorBelow: " << this->SeparatorBelow << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "Nodes: " << this->GetNumberOfNodes() << "\n";
  os << indent << "Fragments: " << this->GetNumberOfFragments() << "\n";
  os << indent << "SplitPolygons: " << this->GetNumberOfSplitPolygons() << "\n";
  os << indent << "Depth: " << this->GetDepth() << "\n";
}
