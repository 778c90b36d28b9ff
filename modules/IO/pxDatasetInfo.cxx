// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxDatasetInfo.h"

#include <vtkCellData.h>
#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkFieldData.h>
#include <vtkHyperTreeGrid.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkRectilinearGrid.h>
#include <vtkSmartPointer.h>
#include <vtkStructuredGrid.h>

#include <nlohmann/json.hpp>

#include <iomanip>
#include <sstream>

namespace parallax
{
namespace
{
void addArrays(std::vector<DatasetInfo::Array>& out, vtkFieldData* fd, const char* association)
{
  if (!fd)
  {
    return;
  }
  for (int i = 0; i < fd->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* a = fd->GetArray(i);
    if (!a)
    {
      continue;
    }
    DatasetInfo::Array info;
    info.Name = a->GetName() ? a->GetName() : "(unnamed)";
    info.Association = association;
    info.DataType = a->GetDataTypeAsString();
    info.Components = a->GetNumberOfComponents();
    info.Tuples = a->GetNumberOfTuples();
    double range[2] = { 0.0, 0.0 };
    if (info.Tuples > 0)
    {
      a->GetRange(range, info.Components == 1 ? 0 : -1);
    }
    info.Range = { range[0], range[1] };
    out.push_back(info);
  }
}
} // namespace

DatasetInfo DatasetInfo::describe(vtkDataObject* data)
{
  DatasetInfo info;
  if (!data)
  {
    return info;
  }
  info.DataType = data->GetClassName();
  if (auto* ds = vtkDataSet::SafeDownCast(data))
  {
    info.Points = ds->GetNumberOfPoints();
    info.Cells = ds->GetNumberOfCells();
    ds->GetBounds(info.Bounds.data());
    addArrays(info.Arrays, ds->GetPointData(), "point");
    addArrays(info.Arrays, ds->GetCellData(), "cell");
    addArrays(info.Arrays, ds->GetFieldData(), "field");
    if (auto* pd = vtkPolyData::SafeDownCast(ds))
    {
      info.Verts = pd->GetNumberOfVerts();
      info.Lines = pd->GetNumberOfLines();
      info.Polys = pd->GetNumberOfPolys();
      info.Strips = pd->GetNumberOfStrips();
    }
    if (auto* img = vtkImageData::SafeDownCast(ds))
    {
      img->GetDimensions(info.Dimensions.data());
      img->GetSpacing(info.Spacing.data());
    }
    else if (auto* sg = vtkStructuredGrid::SafeDownCast(ds))
    {
      sg->GetDimensions(info.Dimensions.data());
    }
    else if (auto* rg = vtkRectilinearGrid::SafeDownCast(ds))
    {
      rg->GetDimensions(info.Dimensions.data());
    }
  }
  else if (auto* htg = vtkHyperTreeGrid::SafeDownCast(data))
  {
    // Not a vtkDataSet: every tree node is a cell (the cell data has one tuple per node).
    info.Cells = htg->GetNumberOfVertices();
    info.Trees = htg->GetNumberOfNonEmptyTrees();
    info.Leaves = htg->GetNumberOfLeaves();
    info.Levels = htg->GetNumberOfLevels();
    htg->GetBounds(info.Bounds.data());
    int dims[3] = { 0, 0, 0 };
    htg->GetDimensions(dims);
    info.Dimensions = { dims[0], dims[1], dims[2] };
    addArrays(info.Arrays, htg->GetCellData(), "cell");
    addArrays(info.Arrays, htg->GetFieldData(), "field");
  }
  else if (auto* cds = vtkCompositeDataSet::SafeDownCast(data))
  {
    info.Points = cds->GetNumberOfPoints();
    info.Cells = cds->GetNumberOfCells();
    bool first = true;
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(cds->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      ++info.Blocks;
      if (auto* block = vtkDataSet::SafeDownCast(it->GetCurrentDataObject()))
      {
        double b[6];
        block->GetBounds(b);
        for (int k = 0; k < 3; ++k)
        {
          info.Bounds[2 * k] = first ? b[2 * k] : std::min(info.Bounds[2 * k], b[2 * k]);
          info.Bounds[2 * k + 1] =
            first ? b[2 * k + 1] : std::max(info.Bounds[2 * k + 1], b[2 * k + 1]);
        }
        first = false;
      }
    }
  }
  return info;
}

std::string DatasetInfo::toText() const
{
  std::ostringstream out;
  out << std::setprecision(6);
  if (!this->File.empty())
  {
    out << "File:       " << this->File;
    if (this->FileSize > 0)
    {
      out << " (" << this->FileSize << " bytes)";
    }
    out << "\n";
  }
  if (!this->Format.empty())
  {
    out << "Format:     " << this->Format << "\n";
  }
  out << "Data type:  " << this->DataType << "\n";
  out << "Points:     " << this->Points << "\n";
  out << "Cells:      " << this->Cells;
  if (this->DataType == "vtkPolyData")
  {
    out << " (verts " << this->Verts << ", lines " << this->Lines << ", polys " << this->Polys
        << ", strips " << this->Strips << ")";
  }
  out << "\n";
  if (this->Blocks > 0)
  {
    out << "Blocks:     " << this->Blocks << "\n";
  }
  if (this->Trees > 0)
  {
    out << "Trees:      " << this->Trees << " (" << this->Leaves << " leaves, " << this->Levels
        << " levels)\n";
  }
  if (this->Dimensions[0] > 0)
  {
    out << "Dimensions: " << this->Dimensions[0] << " x " << this->Dimensions[1] << " x "
        << this->Dimensions[2] << "\n";
  }
  if (this->Spacing[0] > 0)
  {
    out << "Spacing:    " << this->Spacing[0] << " " << this->Spacing[1] << " " << this->Spacing[2]
        << "\n";
  }
  out << "Bounds:     x [" << this->Bounds[0] << ", " << this->Bounds[1] << "]  y ["
      << this->Bounds[2] << ", " << this->Bounds[3] << "]  z [" << this->Bounds[4] << ", "
      << this->Bounds[5] << "]\n";
  out << "Arrays:     " << this->Arrays.size() << "\n";
  for (const auto& a : this->Arrays)
  {
    out << "  " << a.Association << " " << std::quoted(a.Name) << ": " << a.DataType << " x"
        << a.Components << ", " << a.Tuples << " tuples, range [" << a.Range[0] << ", "
        << a.Range[1] << "]\n";
  }
  return out.str();
}

std::string DatasetInfo::toJson() const
{
  nlohmann::json j;
  j["file"] = this->File;
  j["format"] = this->Format;
  j["file_size"] = this->FileSize;
  j["data_type"] = this->DataType;
  j["points"] = this->Points;
  j["cells"] = this->Cells;
  if (this->DataType == "vtkPolyData")
  {
    j["cell_kinds"] = { { "verts", this->Verts },
      { "lines", this->Lines },
      { "polys", this->Polys },
      { "strips", this->Strips } };
  }
  if (this->Blocks > 0)
  {
    j["blocks"] = this->Blocks;
  }
  if (this->Trees > 0)
  {
    j["hyper_tree_grid"] = {
      { "trees", this->Trees }, { "leaves", this->Leaves }, { "levels", this->Levels }
    };
  }
  if (this->Dimensions[0] > 0)
  {
    j["dimensions"] = this->Dimensions;
  }
  if (this->Spacing[0] > 0)
  {
    j["spacing"] = this->Spacing;
  }
  j["bounds"] = this->Bounds;
  j["arrays"] = nlohmann::json::array();
  for (const auto& a : this->Arrays)
  {
    j["arrays"].push_back({ { "name", a.Name },
      { "association", a.Association },
      { "data_type", a.DataType },
      { "components", a.Components },
      { "tuples", a.Tuples },
      { "range", a.Range } });
  }
  return j.dump(2);
}
} // namespace parallax
