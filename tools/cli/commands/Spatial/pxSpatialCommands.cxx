// SPDX-License-Identifier: GPL-3.0-or-later
// `parallax octree INPUT [--depth D] [--threshold T] [--output OUT.htg|OUT.vtu] [--json]` and
// `parallax bsp INPUT [--eye x,y,z] [--output OUT.vtp] [--json]`.
#include "pxAlgorithmMonitor.h"
#include "pxBSPTree.h"
#include "pxCliCommand.h"
#include "pxDataWriter.h"
#include "pxError.h"
#include "pxPointOctree.h"
#include "pxReaderRegistry.h"
#include "pxReporter.h"
#include "pxSpatialRegistration.h"
#include "vtkPxBSPDepthSortFilter.h"
#include "vtkPxBSPTree.h"
#include "vtkPxOctreeFilter.h"

#include <vtkDataObject.h>
#include <vtkHyperTreeGrid.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <string>

namespace
{
std::array<double, 3> parsePoint(const std::string& text, const std::string& option)
{
  std::array<double, 3> p{};
  std::istringstream in(text);
  char c1 = 0, c2 = 0, extra = 0;
  if (!(in >> p[0] >> c1 >> p[1] >> c2 >> p[2]) || c1 != ',' || c2 != ',' || (in >> extra) ||
      !std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
  {
    throw parallax::Error(option, "expected x,y,z (three numbers), got '" + text + "'");
  }
  return p;
}

void checkOutputFolder(const std::string& path)
{
  const auto parent = std::filesystem::path(path).parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent))
  {
    throw parallax::Error(path, "the output folder does not exist");
  }
}

class OctreeCommand : public parallax::CliCommand
{
public:
  CLI::App* setup(CLI::App& app) override
  {
    this->App = app.add_subcommand("octree",
      "Region octree (quadtree for a one-slice image) of a closed surface or of an image with "
      "a threshold: leaves white (outside), black (inside), partial (boundary); for a point "
      "cloud the point octree's size");
    this->App->add_option("input", this->Input, "Closed surface, image/volume or point cloud")
      ->required();
    this->App->add_option("-d,--depth", this->Depth, "Maximum subdivision depth (root = 0)")
      ->check(CLI::Range(0, 16))
      ->capture_default_str();
    this->App->add_option(
      "--threshold", this->Threshold, "Images: voxels with a value >= this are inside");
    this->App->add_option("-o,--output",
      this->Output,
      "Write the octree: .htg (vtkHyperTreeGrid) or .vtu (one box per leaf)");
    this->App->add_flag("--json", this->Json, "Print JSON");
    return this->App;
  }

  int run(std::ostream& out, std::ostream&, parallax::Reporter& reporter) override
  {
    const std::string ext = parallax::ReaderRegistry::extensionOf(this->Output);
    if (!this->Output.empty())
    {
      if (ext != ".htg" && ext != ".vtu")
      {
        throw parallax::Error(this->Output, "the output must be .htg or .vtu");
      }
      checkOutputFolder(this->Output);
    }
    vtkSmartPointer<vtkDataObject> data =
      parallax::ReaderRegistry::instance().read(this->Input, &reporter);
    vtkNew<vtkPxOctreeFilter> filter;
    filter->SetMaxDepth(this->Depth);
    filter->SetGenerateLeafBoxes(ext == ".vtu");
    if (auto* image = vtkImageData::SafeDownCast(data))
    {
      if (this->App->count("--threshold") == 0)
      {
        throw parallax::Error(this->Input, "an image needs --threshold (voxels >= it are inside)");
      }
      filter->SetThreshold(this->Threshold);
      filter->SetInputData(image);
    }
    else if (auto* poly = vtkPolyData::SafeDownCast(data))
    {
      if (poly->GetNumberOfPolys() + poly->GetNumberOfStrips() == 0 &&
          poly->GetNumberOfPoints() > 0)
      {
        return this->pointOctree(poly, out);
      }
      filter->SetInputData(poly);
    }
    else
    {
      throw parallax::Error(this->Input,
        std::string("is a ") + data->GetClassName() +
          ", not a surface (vtkPolyData) or an image (vtkImageData)");
    }
    const auto start = std::chrono::steady_clock::now();
    {
      parallax::AlgorithmMonitor monitor(filter, &reporter, "octree");
      filter->Update();
      if (!filter->GetErrorMessage().empty())
      {
        throw parallax::Error(this->Input, filter->GetErrorMessage());
      }
      if (!monitor.errors().empty())
      {
        throw parallax::Error(this->Input, monitor.firstError());
      }
    }
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (ext == ".htg")
    {
      parallax::DataWriter::write(filter->GetHyperTreeGridOutput(), this->Output);
    }
    else if (ext == ".vtu")
    {
      parallax::DataWriter::write(filter->GetLeafBoxesOutput(), this->Output);
    }
    const double black = filter->GetBlackVolume();
    const double partial = filter->GetPartialVolume();
    if (this->Json)
    {
      nlohmann::json j = { { "input", this->Input },
        { "depth", this->Depth },
        { "depth_reached", filter->GetDepthReached() },
        { "dimension", filter->GetDimension() },
        { "nodes", filter->GetNumberOfNodes() },
        { "leaves",
          { { "white", filter->GetNumberOfWhiteLeaves() },
            { "black", filter->GetNumberOfBlackLeaves() },
            { "partial", filter->GetNumberOfPartialLeaves() } } },
        { "volume",
          { { "inside", black }, { "boundary", partial }, { "upper", black + partial } } },
        { "seconds", seconds } };
      if (!this->Output.empty())
      {
        j["output"] = this->Output;
      }
      out << j.dump(2) << "\n";
      return 0;
    }
    const bool quad = filter->GetDimension() == 2;
    out << (quad ? "Quadtree" : "Octree") << " of " << this->Input << " (depth " << this->Depth
        << ", reached " << filter->GetDepthReached() << ")\n";
    out << "Nodes:  " << filter->GetNumberOfNodes() << "\n";
    out << "Leaves: " << filter->GetNumberOfWhiteLeaves() << " white, "
        << filter->GetNumberOfBlackLeaves() << " black, " << filter->GetNumberOfPartialLeaves()
        << " partial\n";
    out << std::setprecision(10) << (quad ? "Area:   " : "Volume: ") << "inside (black) " << black
        << ", boundary (partial) " << partial << "; the true value lies in [" << black << ", "
        << black + partial << "]\n";
    if (!this->Output.empty())
    {
      out << "Wrote " << this->Output << "\n";
    }
    return 0;
  }

private:
  /** A point cloud: the point octree used for searches and level of detail. */
  int pointOctree(vtkPolyData* cloud, std::ostream& out)
  {
    if (!this->Output.empty() || this->App->count("--threshold") > 0)
    {
      throw parallax::Error(
        this->Input, "is a point cloud: its octree has no --output or --threshold");
    }
    const auto n = static_cast<std::size_t>(cloud->GetNumberOfPoints());
    std::vector<double> xyz(3 * n);
    for (std::size_t i = 0; i < n; ++i)
    {
      cloud->GetPoint(static_cast<vtkIdType>(i), &xyz[3 * i]);
    }
    const auto start = std::chrono::steady_clock::now();
    parallax::PointOctree tree;
    tree.build(xyz.data(), n);
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::size_t leaves = 0;
    for (const auto& node : tree.nodes())
    {
      leaves += node.FirstChild < 0;
    }
    if (this->Json)
    {
      const nlohmann::json j = { { "input", this->Input },
        { "kind", "point octree" },
        { "points", n },
        { "nodes", tree.nodes().size() },
        { "leaves", leaves },
        { "depth", tree.depth() },
        { "seconds", seconds } };
      out << j.dump(2) << "\n";
      return 0;
    }
    out << "Point octree of " << this->Input << "\n";
    out << "Points: " << n << "\n";
    out << "Nodes:  " << tree.nodes().size() << " (" << leaves << " leaves), depth " << tree.depth()
        << "\n";
    return 0;
  }

  CLI::App* App = nullptr;
  std::string Input, Output;
  int Depth = 6;
  double Threshold = 0;
  bool Json = false;
};

class BSPCommand : public parallax::CliCommand
{
public:
  CLI::App* setup(CLI::App& app) override
  {
    this->App = app.add_subcommand("bsp",
      "Autopartition BSP tree of a surface's polygons; with --eye the triangles in exact "
      "back-to-front (painter's) order");
    this->App->add_option("input", this->Input, "Surface file")->required();
    this->App->add_option("--eye", this->Eye, "Eye point x,y,z for the back-to-front order");
    this->App->add_option(
      "-o,--output", this->Output, "Write the triangles in back-to-front order for --eye (.vtp)");
    this->App->add_option("--candidates", this->Candidates, "Polygon planes tried per node")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
    this->App
      ->add_option("--split-weight",
        this->SplitWeight,
        "Cost of one split polygon against one polygon of imbalance")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
    this->App
      ->add_option("--tolerance",
        this->Tolerance,
        "Vertices this close to a plane (times the bounding-box diagonal) count as on it")
      ->check(CLI::Range(0.0, 0.1))
      ->capture_default_str();
    this->App
      ->add_option("--power-below",
        this->PowerBelow,
        "Nodes of at most this many fragments that each lie in their own power cell become "
        "leaves drawn in power-distance order (0: never)")
      ->check(CLI::Range(0, 1 << 30))
      ->capture_default_str();
    this->App
      ->add_option("--power-weight-sweeps",
        this->PowerWeightSweeps,
        "Sweeps of the point weights that give more triangles an empty ball (0: none)")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
    this->App->add_flag("--json", this->Json, "Print JSON");
    return this->App;
  }

  int run(std::ostream& out, std::ostream&, parallax::Reporter& reporter) override
  {
    std::array<double, 3> eye{};
    const bool haveEye = !this->Eye.empty();
    if (haveEye)
    {
      eye = parsePoint(this->Eye, "--eye");
    }
    if (!this->Output.empty())
    {
      if (!haveEye)
      {
        throw parallax::Error("--output", "needs --eye x,y,z (the order depends on the eye)");
      }
      if (parallax::ReaderRegistry::extensionOf(this->Output) != ".vtp")
      {
        throw parallax::Error(this->Output, "the output must be .vtp");
      }
      checkOutputFolder(this->Output);
    }
    vtkSmartPointer<vtkDataObject> data =
      parallax::ReaderRegistry::instance().read(this->Input, &reporter);
    auto* poly = vtkPolyData::SafeDownCast(data);
    if (!poly)
    {
      throw parallax::Error(
        this->Input, std::string("is a ") + data->GetClassName() + ", not a surface (vtkPolyData)");
    }
    vtkNew<vtkPxBSPDepthSortFilter> sorter;
    vtkPxBSPTree* tree = sorter->GetTree();
    tree->SetCandidates(this->Candidates);
    tree->SetSplitWeight(this->SplitWeight);
    tree->SetTolerance(this->Tolerance);
    tree->SetPowerBelow(this->PowerBelow);
    tree->SetPowerWeightSweeps(this->PowerWeightSweeps);
    if (!this->Output.empty())
    {
      // The filter builds the tree once and writes its fragments in painter's order.
      sorter->SetInputData(poly);
      sorter->SetEyePosition(eye.data());
      parallax::AlgorithmMonitor monitor(sorter, &reporter, "bsp");
      sorter->Update();
      if (!tree->GetErrorMessage().empty())
      {
        throw parallax::Error(this->Input, tree->GetErrorMessage());
      }
      if (!monitor.errors().empty())
      {
        throw parallax::Error(this->Input, monitor.firstError());
      }
      parallax::DataWriter::write(sorter->GetOutput(), this->Output);
    }
    else if (!tree->BuildTree(poly))
    {
      throw parallax::Error(this->Input, tree->GetErrorMessage());
    }
    double traversalMs = 0;
    if (haveEye)
    {
      std::vector<std::uint32_t> order;
      const auto start = std::chrono::steady_clock::now();
      tree->GetTree().backToFront(eye.data(), order);
      traversalMs =
        1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    if (this->Json)
    {
      nlohmann::json j = { { "input", this->Input },
        { "polygons", tree->GetNumberOfInputPolygons() },
        { "nodes", tree->GetNumberOfNodes() },
        { "fragments", tree->GetNumberOfFragments() },
        { "split_polygons", tree->GetNumberOfSplitPolygons() },
        { "depth", tree->GetDepth() },
        { "clusters", tree->GetTree().numberOfClusters() },
        { "cluster_fragments", tree->GetTree().numberOfClusterFragments() },
        { "power_leaves", tree->GetTree().numberOfPowerLeaves() },
        { "power_fragments", tree->GetTree().numberOfPowerFragments() },
        { "power_weight_seconds", tree->GetTree().weightSeconds() },
        { "build_seconds", tree->GetBuildTime() } };
      if (haveEye)
      {
        j["eye"] = { eye[0], eye[1], eye[2] };
        j["traversal_ms"] = traversalMs;
      }
      if (!this->Output.empty())
      {
        j["output"] = this->Output;
      }
      out << j.dump(2) << "\n";
      return 0;
    }
    out << "BSP tree of " << this->Input << "\n";
    out << "Polygons:  " << tree->GetNumberOfInputPolygons() << " triangles\n";
    out << "Nodes:     " << tree->GetNumberOfNodes() << "\n";
    out << "Fragments: " << tree->GetNumberOfFragments() << " (" << tree->GetNumberOfSplitPolygons()
        << " polygons split)\n";
    out << "Depth:     " << tree->GetDepth() << "\n";
    out << "Clusters:  " << tree->GetTree().numberOfClusters() << " convex leaves with "
        << tree->GetTree().numberOfClusterFragments() << " fragments\n";
    out << std::setprecision(4) << "Build:     " << tree->GetBuildTime() << " s\n";
    if (haveEye)
    {
      out << "Traversal: " << traversalMs << " ms from " << eye[0] << "," << eye[1] << "," << eye[2]
          << "\n";
    }
    if (!this->Output.empty())
    {
      out << "Wrote " << this->Output << "\n";
    }
    return 0;
  }

private:
  CLI::App* App = nullptr;
  std::string Input, Eye, Output;
  int Candidates = parallax::BSPTree::Options{}.Candidates;
  double SplitWeight = parallax::BSPTree::Options{}.SplitWeight;
  double Tolerance = 1e-6;
  int PowerBelow = parallax::BSPTree::Options{}.PowerBelow;
  int PowerWeightSweeps = parallax::BSPTree::Options{}.PowerWeightSweeps;
  bool Json = false;
};

const bool registered =
  parallax::registerCliCommand([] { return std::make_unique<OctreeCommand>(); }) &&
  parallax::registerCliCommand([] { return std::make_unique<BSPCommand>(); }) &&
  parallax::registerCliStartup([] { parallax::registerSpatialFilters(); });
} // namespace
