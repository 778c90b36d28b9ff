// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkPxOctreeFilter.h"

#include "pxError.h"
#include "pxRegionOctree.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDemandDrivenPipeline.h>
#include <vtkDoubleArray.h>
#include <vtkHyperTreeGrid.h>
#include <vtkHyperTreeGridNonOrientedCursor.h>
#include <vtkImageData.h>
#include <vtkImplicitFunction.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTriangleFilter.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <memory>

vtkStandardNewMacro(vtkPxOctreeFilter);
vtkCxxSetObjectMacro(vtkPxOctreeFilter, ImplicitFunction, vtkImplicitFunction);

namespace
{
void fillTree(const parallax::RegionOctree& tree,
  std::int64_t node,
  vtkHyperTreeGridNonOrientedCursor* cursor,
  vtkUnsignedCharArray* state,
  vtkUnsignedCharArray* level)
{
  const auto& n = tree.nodes()[static_cast<std::size_t>(node)];
  const vtkIdType id = cursor->GetGlobalNodeIndex();
  state->InsertValue(id, static_cast<unsigned char>(n.State));
  level->InsertValue(id, n.Level);
  if (n.FirstChild < 0)
  {
    return;
  }
  cursor->SubdivideLeaf();
  for (int c = 0; c < tree.childrenPerNode(); ++c)
  {
    cursor->ToChild(static_cast<unsigned char>(c));
    fillTree(tree, n.FirstChild + c, cursor, state, level);
    cursor->ToParent();
  }
}

parallax::TriangleMesh meshOf(vtkPolyData* input)
{
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(input);
  triangles->PassVertsOff();
  triangles->PassLinesOff();
  triangles->Update();
  vtkPolyData* tri = triangles->GetOutput();
  parallax::TriangleMesh mesh;
  mesh.Points.resize(static_cast<std::size_t>(tri->GetNumberOfPoints()) * 3);
  for (vtkIdType i = 0; i < tri->GetNumberOfPoints(); ++i)
  {
    tri->GetPoint(i, &mesh.Points[3 * static_cast<std::size_t>(i)]);
  }
  vtkCellArray* polys = tri->GetPolys();
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts);)
  {
    if (npts == 3)
    {
      mesh.Triangles.insert(mesh.Triangles.end(), { pts[0], pts[1], pts[2] });
    }
  }
  return mesh;
}
} // namespace

vtkPxOctreeFilter::vtkPxOctreeFilter()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(2);
}

vtkPxOctreeFilter::~vtkPxOctreeFilter()
{
  this->SetImplicitFunction(nullptr);
}

vtkMTimeType vtkPxOctreeFilter::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->ImplicitFunction)
  {
    t = std::max(t, this->ImplicitFunction->GetMTime());
  }
  return t;
}

int vtkPxOctreeFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

int vtkPxOctreeFilter::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(
    vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkHyperTreeGrid" : "vtkUnstructuredGrid");
  return 1;
}

vtkHyperTreeGrid* vtkPxOctreeFilter::GetHyperTreeGridOutput()
{
  return vtkHyperTreeGrid::SafeDownCast(this->GetOutputDataObject(0));
}

vtkUnstructuredGrid* vtkPxOctreeFilter::GetLeafBoxesOutput()
{
  return vtkUnstructuredGrid::SafeDownCast(this->GetOutputDataObject(1));
}

vtkTypeBool vtkPxOctreeFilter::ProcessRequest(vtkInformation* request,
  vtkInformationVector** inInfo,
  vtkInformationVector* outInfo)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    return this->RequestData(request, inInfo, outInfo);
  }
  return this->Superclass::ProcessRequest(request, inInfo, outInfo);
}

int vtkPxOctreeFilter::RequestData(vtkInformation*,
  vtkInformationVector** inInfo,
  vtkInformationVector* outInfo)
{
  this->ErrorMessage.clear();
  this->NumberOfWhiteLeaves = this->NumberOfBlackLeaves = this->NumberOfPartialLeaves = 0;
  this->NumberOfNodes = 0;
  this->BlackVolume = this->PartialVolume = 0;
  this->DepthReached = 0;
  vtkHyperTreeGrid* htg = vtkHyperTreeGrid::GetData(outInfo, 0);
  vtkUnstructuredGrid* boxes = vtkUnstructuredGrid::GetData(outInfo, 1);
  vtkDataObject* input = nullptr;
  if (inInfo[0]->GetNumberOfInformationObjects() > 0)
  {
    input = inInfo[0]->GetInformationObject(0)->Get(vtkDataObject::DATA_OBJECT());
  }

  parallax::RegionOctree tree;
  try
  {
    std::unique_ptr<parallax::RegionClassifier> classifier;
    parallax::OctreeBox domain;
    const bool userBounds = this->Bounds[1] > this->Bounds[0] && this->Bounds[3] > this->Bounds[2];
    auto setUserDomain = [&](int dimension)
    {
      for (std::size_t a = 0; a < 3; ++a)
      {
        domain.Min[a] = this->Bounds[2 * a];
        domain.Max[a] = this->Bounds[2 * a + 1];
      }
      if (dimension == 2 && !(domain.Max[2] > domain.Min[2]))
      {
        domain.Max[2] = domain.Min[2] + 1.0;
      }
    };
    if (this->ImplicitFunction)
    {
      if (!userBounds)
      {
        throw parallax::Error("implicit function", "set Bounds: the octree domain is unknown");
      }
      const int dimension = this->Bounds[5] > this->Bounds[4] ? 3 : 2;
      setUserDomain(dimension);
      vtkImplicitFunction* f = this->ImplicitFunction;
      classifier = std::make_unique<parallax::ImplicitRegionClassifier>(
        [f](const double p[3])
        {
          double q[3] = { p[0], p[1], p[2] };
          return f->FunctionValue(q);
        },
        this->LipschitzConstant,
        dimension);
    }
    else if (auto* cloud = vtkPolyData::SafeDownCast(input);
             cloud && cloud->GetNumberOfPolys() + cloud->GetNumberOfStrips() == 0 &&
             cloud->GetNumberOfPoints() > 0)
    {
      // A point cloud: occupancy (partial = occupied, white = empty).
      const auto n = static_cast<std::size_t>(cloud->GetNumberOfPoints());
      std::vector<double> xyz(3 * n);
      for (std::size_t i = 0; i < n; ++i)
      {
        cloud->GetPoint(static_cast<vtkIdType>(i), &xyz[3 * i]);
      }
      classifier = std::make_unique<parallax::PointRegionClassifier>(xyz.data(), n);
      if (userBounds)
      {
        setUserDomain(3);
      }
      else
      {
        double b[6];
        cloud->GetBounds(b);
        domain = parallax::cubicDomain(b); // a flat cloud still gets a cube
      }
    }
    else if (auto* poly = vtkPolyData::SafeDownCast(input))
    {
      classifier = std::make_unique<parallax::MeshRegionClassifier>(meshOf(poly), "surface");
      if (userBounds)
      {
        setUserDomain(3);
      }
      else
      {
        double b[6];
        poly->GetBounds(b);
        domain = parallax::cubicDomain(b);
      }
    }
    else if (auto* image = vtkImageData::SafeDownCast(input))
    {
      vtkDataArray* scalars = image->GetPointData()->GetScalars();
      if (!scalars && image->GetPointData()->GetNumberOfArrays() > 0)
      {
        scalars = image->GetPointData()->GetArray(0);
      }
      if (!scalars)
      {
        throw parallax::Error("image", "has no point scalars to threshold");
      }
      int dims[3];
      image->GetDimensions(dims);
      if ((dims[0] == 1 || dims[1] == 1) && dims[0] * dims[1] * dims[2] > 1)
      {
        throw parallax::Error("image", "a 2-D image must lie in the xy plane (z dimension 1)");
      }
      double origin[3];
      double spacing[3];
      image->GetOrigin(origin);
      image->GetSpacing(spacing);
      auto image_classifier = std::make_unique<parallax::ImageRegionClassifier>(
        std::array<int, 3>{ { dims[0], dims[1], dims[2] } },
        std::array<double, 3>{ { origin[0], origin[1], origin[2] } },
        std::array<double, 3>{ { spacing[0], spacing[1], spacing[2] } },
        [scalars](std::int64_t id) { return scalars->GetComponent(id, 0); },
        this->Threshold);
      domain = image_classifier->domain();
      classifier = std::move(image_classifier);
    }
    else
    {
      throw parallax::Error(
        "octree", "needs a surface (vtkPolyData), an image (vtkImageData) or an implicit function");
    }
    tree.build(domain, this->MaxDepth, *classifier);
  }
  catch (const parallax::Error& e)
  {
    this->ErrorMessage = e.reason();
    vtkErrorMacro(<< e.what());
    return 0;
  }

  const auto& s = tree.statistics();
  this->NumberOfWhiteLeaves = s.WhiteLeaves;
  this->NumberOfBlackLeaves = s.BlackLeaves;
  this->NumberOfPartialLeaves = s.PartialLeaves;
  this->NumberOfNodes = s.Nodes;
  this->DepthReached = s.Depth;
  this->Dimension = tree.dimension();
  this->BlackVolume = s.BlackVolume;
  this->PartialVolume = s.PartialVolume;

  // The hyper tree grid: one tree, 2 x 2 (x 2) grid points around the domain.
  const auto& root = tree.nodes().front().Box;
  htg->Initialize();
  htg->SetBranchFactor(2);
  htg->SetDimensions(2, 2, tree.dimension() == 3 ? 2 : 1);
  vtkNew<vtkDoubleArray> xs;
  vtkNew<vtkDoubleArray> ys;
  vtkNew<vtkDoubleArray> zs;
  xs->InsertNextValue(root.Min[0]);
  xs->InsertNextValue(root.Max[0]);
  ys->InsertNextValue(root.Min[1]);
  ys->InsertNextValue(root.Max[1]);
  zs->InsertNextValue(tree.dimension() == 3 ? root.Min[2] : 0.5 * (root.Min[2] + root.Max[2]));
  if (tree.dimension() == 3)
  {
    zs->InsertNextValue(root.Max[2]);
  }
  htg->SetXCoordinates(xs);
  htg->SetYCoordinates(ys);
  htg->SetZCoordinates(zs);
  vtkNew<vtkUnsignedCharArray> state;
  state->SetName("state");
  vtkNew<vtkUnsignedCharArray> level;
  level->SetName("level");
  vtkNew<vtkHyperTreeGridNonOrientedCursor> cursor;
  htg->InitializeNonOrientedCursor(cursor, 0, true);
  cursor->SetGlobalIndexStart(0);
  fillTree(tree, 0, cursor, state, level);
  htg->GetCellData()->AddArray(level);
  htg->GetCellData()->SetScalars(state);

  boxes->Initialize();
  if (this->GenerateLeafBoxes)
  {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    vtkNew<vtkCellArray> cells;
    vtkNew<vtkUnsignedCharArray> leafState;
    leafState->SetName("state");
    vtkNew<vtkUnsignedCharArray> leafLevel;
    leafLevel->SetName("level");
    const bool three = tree.dimension() == 3;
    for (const auto& n : tree.nodes())
    {
      if (n.FirstChild >= 0)
      {
        continue;
      }
      vtkIdType ids[8];
      const int corners = three ? 8 : 4;
      const double zmid = 0.5 * (n.Box.Min[2] + n.Box.Max[2]);
      for (int k = 0; k < corners; ++k)
      {
        ids[k] = points->InsertNextPoint((k & 1) ? n.Box.Max[0] : n.Box.Min[0],
          (k & 2) ? n.Box.Max[1] : n.Box.Min[1],
          three ? ((k & 4) ? n.Box.Max[2] : n.Box.Min[2]) : zmid);
      }
      cells->InsertNextCell(corners, ids);
      leafState->InsertNextValue(static_cast<unsigned char>(n.State));
      leafLevel->InsertNextValue(n.Level);
    }
    boxes->SetPoints(points);
    boxes->SetCells(three ? VTK_VOXEL : VTK_PIXEL, cells);
    boxes->GetCellData()->AddArray(leafLevel);
    boxes->GetCellData()->SetScalars(leafState);
  }
  return 1;
}

void vtkPxOctreeFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaxDepth: " << this->MaxDepth << "\n";
  os << indent << "Threshold: " << this->Threshold << "\n";
  os << indent << "LipschitzConstant: " << this->LipschitzConstant << "\n";
  os << indent << "ImplicitFunction: " << this->ImplicitFunction << "\n";
  os << indent << "GenerateLeafBoxes: " << this->GenerateLeafBoxes << "\n";
  os << indent << "Leaves white/black/partial: " << this->NumberOfWhiteLeaves << "/"
     << this->NumberOfBlackLeaves << "/" << this->NumberOfPartialLeaves << "\n";
  os << indent << "BlackVolume: " << this->BlackVolume << "\n";
  os << indent << "PartialVolume: " << this->PartialVolume << "\n";
}
