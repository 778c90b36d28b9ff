// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxSpatialRegistration.h"

#include "pxBSPTree.h"
#include "pxFilterRegistry.h"
#include "pxReaderRegistry.h"
#include "vtkPxBSPDepthSortFilter.h"
#include "vtkPxBSPTree.h"
#include "vtkPxOctreeFilter.h"
#include "vtkPxOctreeLeavesFilter.h"
#include "vtkPxPointCloudLODFilter.h"

#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <vtkXMLHyperTreeGridReader.h>

#include <limits>
#include <string>
#include <vector>

namespace parallax
{
namespace
{
using Type = FilterProperty::Type;
constexpr double Inf = std::numeric_limits<double>::infinity();

FilterProperty choice(std::string name,
  std::string label,
  std::vector<std::string> choices,
  std::string help)
{
  std::string first = choices.front();
  return FilterProperty::textual(std::move(name),
    std::move(label),
    Type::Choice,
    std::move(choices),
    std::move(first),
    std::move(help));
}

void addFilters()
{
  FilterRegistry& registry = FilterRegistry::instance();
  {
    FilterEntry e;
    e.Name = "octree";
    e.Label = "Region octree";
    e.Help = "The seed's region octree (quadtree for a one-slice image): cells white (outside), "
             "black (inside) or partial (boundary), partial ones subdivided to the depth. Input: "
             "a closed surface, an image or volume (voxels >= threshold are inside) or a point "
             "cloud (partial = occupied). Output: the leaf boxes with the cell field 'state' "
             "and the statistics as field data, or the vtkHyperTreeGrid (Parallax::Spatial).";
    e.Provider = "Parallax::Spatial";
    e.Properties = {
      FilterProperty::numeric(
        "depth", "Depth", Type::Integer, { 5 }, 0, 12, "maximum subdivision (root = 0)"),
      FilterProperty::numeric("threshold",
        "Threshold",
        Type::Number,
        { 0.5 },
        -Inf,
        Inf,
        "images: voxels with a value >= this are inside"),
      choice("output",
        "Output",
        { "leaves", "tree" },
        "leaves: one box per leaf (an unstructured grid); tree: the vtkHyperTreeGrid (.htg)"),
      FilterProperty::numeric(
        "white", "Keep white leaves", Type::Boolean, { 0 }, 0, 1, "leaves output only"),
    };
    e.Create = [](const FilterParameters& p) -> vtkSmartPointer<vtkAlgorithm>
    {
      if (p.string("output") == "tree")
      {
        auto octree = vtkSmartPointer<vtkPxOctreeFilter>::New();
        octree->SetMaxDepth(static_cast<int>(p.number("depth")));
        octree->SetThreshold(p.number("threshold"));
        octree->GenerateLeafBoxesOff();
        return octree;
      }
      auto leaves = vtkSmartPointer<vtkPxOctreeLeavesFilter>::New();
      leaves->SetMaxDepth(static_cast<int>(p.number("depth")));
      leaves->SetThreshold(p.number("threshold"));
      leaves->SetKeepWhiteLeaves(p.number("white") != 0.0);
      return leaves;
    };
    registry.add(std::move(e));
  }
  {
    FilterEntry e;
    e.Name = "point_lod";
    e.Label = "Point-cloud level of detail";
    e.Help = "The points a point octree draws for one camera: per node the depth at which its "
             "projected size falls below the pixel threshold (one point per such node), nodes "
             "outside the view culled. The GUI's Spatial panel does this live while the camera "
             "moves (Parallax::Spatial).";
    e.Provider = "Parallax::Spatial";
    e.Properties = {
      FilterProperty::numeric(
        "eye", "Eye", Type::Vector3, { 0, 0, 2 }, -Inf, Inf, "camera position"),
      FilterProperty::numeric(
        "focal_point", "Focal point", Type::Vector3, { 0, 0, 0 }, -Inf, Inf, "look at"),
      FilterProperty::numeric("relative",
        "Relative to the data",
        Type::Boolean,
        { 1 },
        0,
        1,
        "eye and focal point in bounding-box diagonals from the data's centre"),
      FilterProperty::numeric(
        "view_angle", "View angle", Type::Number, { 30 }, 1, 179, "vertical, degrees"),
      FilterProperty::numeric(
        "viewport", "Viewport height", Type::Integer, { 1080 }, 1, 100000, "pixels"),
      FilterProperty::numeric(
        "pixels", "Pixel threshold", Type::Number, { 2 }, 0, 1e6, "node size on screen"),
      FilterProperty::numeric(
        "culling", "Frustum culling", Type::Boolean, { 1 }, 0, 1, "skip unseen nodes"),
      FilterProperty::numeric(
        "leaf_size", "Leaf size", Type::Integer, { 32 }, 1, 1 << 20, "points per leaf"),
      FilterProperty::numeric("budget",
        "Point budget",
        Type::Integer,
        { 0 },
        0,
        4e9,
        "at most this many points, largest nodes refined first (0: no limit)"),
    };
    e.Create = [](const FilterParameters& p) -> vtkSmartPointer<vtkAlgorithm>
    {
      const auto eye = p.numbers("eye");
      const auto focal = p.numbers("focal_point");
      vtkNew<vtkCamera> camera;
      camera->SetPosition(eye[0], eye[1], eye[2]);
      camera->SetFocalPoint(focal[0], focal[1], focal[2]);
      camera->SetViewAngle(p.number("view_angle"));
      auto lod = vtkSmartPointer<vtkPxPointCloudLODFilter>::New();
      lod->SetCamera(camera);
      lod->SetCameraRelativeToBounds(p.number("relative") != 0.0);
      const int height = static_cast<int>(p.number("viewport"));
      lod->SetViewportSize(height * 16 / 9, height);
      lod->SetPixelThreshold(p.number("pixels"));
      lod->SetFrustumCulling(p.number("culling") != 0.0);
      lod->SetLeafSize(static_cast<int>(p.number("leaf_size")));
      lod->SetPointBudget(static_cast<vtkIdType>(p.number("budget")));
      return lod;
    };
    registry.add(std::move(e));
  }
  {
    FilterEntry e;
    e.Name = "bsp_sort";
    e.Label = "BSP back-to-front order";
    e.Help = "The triangles of a surface in exact back-to-front (painter's) order for one eye "
             "point, from an autopartition BSP tree (polygons split where needed), so "
             "translucent surfaces blend correctly without depth peeling (Parallax::Spatial).";
    e.Provider = "Parallax::Spatial";
    e.Properties = {
      FilterProperty::numeric("eye", "Eye", Type::Vector3, { 0, 0, 2 }, -Inf, Inf, "eye point"),
      FilterProperty::numeric("relative",
        "Relative to the data",
        Type::Boolean,
        { 1 },
        0,
        1,
        "eye in bounding-box diagonals from the data's centre"),
      FilterProperty::numeric("candidates",
        "Candidates",
        Type::Integer,
        { static_cast<double>(parallax::BSPTree::Options{}.Candidates) },
        1,
        1000,
        "planes per node"),
      FilterProperty::numeric("split_weight",
        "Split weight",
        Type::Number,
        { parallax::BSPTree::Options{}.SplitWeight },
        0,
        1e6,
        "cost of one split polygon against one polygon of imbalance"),
      FilterProperty::numeric("tolerance",
        "Tolerance",
        Type::Number,
        { 1e-6 },
        0,
        0.1,
        "on-plane distance, times the bounding-box diagonal"),
      FilterProperty::numeric("power_below",
        "Power leaves below",
        Type::Integer,
        { static_cast<double>(parallax::BSPTree::Options{}.PowerBelow) },
        0,
        1 << 30,
        "nodes of at most this many fragments in their own power cells are leaves (0: never)"),
    };
    e.Create = [](const FilterParameters& p) -> vtkSmartPointer<vtkAlgorithm>
    {
      auto sort = vtkSmartPointer<vtkPxBSPDepthSortFilter>::New();
      const auto eye = p.numbers("eye");
      sort->SetEyePosition(eye[0], eye[1], eye[2]);
      sort->SetEyeRelativeToBounds(p.number("relative") != 0.0);
      sort->GetTree()->SetCandidates(static_cast<int>(p.number("candidates")));
      sort->GetTree()->SetSplitWeight(p.number("split_weight"));
      sort->GetTree()->SetTolerance(p.number("tolerance"));
      sort->GetTree()->SetPowerBelow(static_cast<int>(p.number("power_below")));
      return sort;
    };
    registry.add(std::move(e));
  }
}
} // namespace

void registerSpatialReaders(ReaderRegistry& registry)
{
  ReaderEntry htg;
  htg.Name = "VTK XML HyperTreeGrid (octree)";
  htg.Extensions = { ".htg" };
  htg.Create = [](const std::string& path) -> vtkSmartPointer<vtkAlgorithm>
  {
    auto reader = vtkSmartPointer<vtkXMLHyperTreeGridReader>::New();
    reader->SetFileName(path.c_str());
    return reader;
  };
  registry.add(std::move(htg));
}

void registerSpatialFilters()
{
  static const bool done = []
  {
    addFilters();
    registerSpatialReaders(ReaderRegistry::instance());
    return true;
  }();
  (void)done;
}

namespace
{
// Also when the library is loaded (Python's "import parallax" loads every module's library):
// vtkPxRegistryFilter and scene files there see these entries without a call.
const bool registeredOnLoad = (registerSpatialFilters(), true);
} // namespace
} // namespace parallax
