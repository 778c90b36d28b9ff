// SPDX-License-Identifier: GPL-3.0-or-later
// `parallax csg A B --op union|intersection|difference --output OUT [--json]` (or --tree T.json),
// `parallax spline [PATCHES.bpt|.json] [--teapot] [--resolution N] --output OUT [--json]` and
// `parallax implicit SHAPE.json|'{...}' [--resolution N] [--bounds ...] --output OUT [--json]`.
#include "pxCliCommand.h"
#include "pxCsgTree.h"
#include "pxDataWriter.h"
#include "pxError.h"
#include "pxImplicitShape.h"
#include "pxMeshBoolean.h"
#include "pxMeshMeasures.h"
#include "pxModelingRegistration.h"
#include "pxReaderRegistry.h"
#include "pxReporter.h"
#include "pxSplineSurface.h"

#include <vtkDataObject.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using json = nlohmann::json;
using Clock = std::chrono::steady_clock;
const std::string surfaceExtensions = ".vtp, .vtk, .stl, .ply or .obj";

double secondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/** Fail before the work when the output cannot be written (type or folder). */
void checkOutput(const std::string& path)
{
  if (path.empty())
  {
    return;
  }
  const std::string ext = parallax::ReaderRegistry::extensionOf(path);
  if (ext != ".vtp" && ext != ".vtk" && ext != ".stl" && ext != ".ply" && ext != ".obj")
  {
    throw parallax::Error(
      path, "unsupported output type '" + ext + "' (use " + surfaceExtensions + ")");
  }
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent))
  {
    throw parallax::Error(path, "output folder does not exist");
  }
}

json boundsJson(vtkPolyData* mesh)
{
  double b[6] = { 0, 0, 0, 0, 0, 0 };
  if (mesh->GetNumberOfPoints() > 0)
  {
    mesh->GetBounds(b);
  }
  return json::array({ b[0], b[1], b[2], b[3], b[4], b[5] });
}

vtkSmartPointer<vtkPolyData> readSurface(const std::string& path, parallax::Reporter& reporter)
{
  vtkSmartPointer<vtkDataObject> data = parallax::ReaderRegistry::instance().read(path, &reporter);
  vtkSmartPointer<vtkPolyData> poly = vtkPolyData::SafeDownCast(data);
  if (!poly)
  {
    throw parallax::Error(
      path, std::string("is a ") + data->GetClassName() + ", not a surface mesh (vtkPolyData)");
  }
  return poly;
}

void printJson(std::ostream& out, const json& facts)
{
  out << facts.dump(2) << "\n";
}

class CsgCommand : public parallax::CliCommand
{
public:
  CLI::App* setup(CLI::App& app) override
  {
    this->App = app.add_subcommand("csg",
      "Union, intersection or difference of two closed meshes (CGAL corefinement, exact), or "
      "a whole CSG tree from a JSON file");
    this->App->add_option("inputs", this->Inputs, "The two closed meshes A and B")->expected(0, 2);
    this->App->add_option("--op", this->Operation, "union, intersection or difference (A - B)")
      ->check(CLI::IsMember({ "union", "intersection", "difference" }))
      ->capture_default_str();
    this->App->add_option("--tree", this->Tree, "Evaluate a CSG tree (JSON) instead of A op B");
    this->App->add_option(
      "-o,--output", this->Output, "Write the result (" + surfaceExtensions + ")");
    this->App->add_flag("--json", this->Json, "Print the facts as JSON");
    this->App->add_flag("--fast",
      this->Fast,
      "Double-precision intersection points (Epick) instead of exact ones (Epeck)");
    this->App->add_flag("--no-input-check",
      this->NoInputCheck,
      "Skip the whole-mesh self-intersection test of the inputs");
    this->App->add_flag(
      "--check-result", this->CheckResult, "Also test the result for self-intersections");
    return this->App;
  }

  int run(std::ostream& out, std::ostream&, parallax::Reporter& reporter) override
  {
    if (this->Tree.empty() && this->Inputs.size() != 2)
    {
      throw parallax::Error("csg", "give two meshes A B (or --tree TREE.json)");
    }
    if (!this->Tree.empty() && !this->Inputs.empty())
    {
      throw parallax::Error("csg", "give either two meshes or --tree, not both");
    }
    if (this->Output.empty() && !this->Json)
    {
      throw parallax::Error("csg", "nothing to do: give --output OUT and/or --json");
    }
    checkOutput(this->Output);
    parallax::BooleanOptions options;
    options.CheckSelfIntersections = !this->NoInputCheck;
    options.ExactConstructions = !this->Fast;
    options.CheckResult = this->CheckResult;

    json facts;
    vtkSmartPointer<vtkPolyData> result;
    const auto start = Clock::now();
    if (!this->Tree.empty())
    {
      const parallax::CsgTree tree = parallax::CsgTree::load(this->Tree);
      result = tree.evaluate(&reporter, options);
      facts["tree"] = this->Tree;
      facts["operations"] = tree.operationCount();
      facts["leaves"] = tree.leafCount();
      const parallax::MeshMeasures m = parallax::measureMesh(result);
      facts["volume"] = m.Volume;
      facts["closed"] = m.closed();
      facts["triangles"] = m.Triangles;
      facts["points"] = result->GetNumberOfPoints();
    }
    else
    {
      const auto op = parallax::parseBooleanOperation(this->Operation);
      auto a = readSurface(this->Inputs[0], reporter);
      auto b = readSurface(this->Inputs[1], reporter);
      const double readSeconds = secondsSince(start);
      const parallax::BooleanResult r =
        parallax::booleanOperation(a, b, op, options, this->Inputs[0], this->Inputs[1]);
      result = r.Mesh;
      facts["operation"] = parallax::booleanOperationName(op);
      facts["inputs"] = json::array({ this->Inputs[0], this->Inputs[1] });
      facts["volume"] = r.Volume;
      facts["closed"] = r.Closed;
      facts["triangles"] = r.Triangles;
      facts["points"] = result->GetNumberOfPoints();
      if (r.ResultChecked)
      {
        facts["self_intersecting"] = r.SelfIntersecting;
      }
      facts["repaired_input_triangles"] = r.RepairedInputTriangles;
      facts["repaired_result_triangles"] = r.RepairedResultTriangles;
      facts["kernel"] = this->Fast ? "epick" : "epeck";
      facts["seconds"] = { { "read", readSeconds },
        { "convert", r.ConvertSeconds },
        { "check", r.CheckSeconds },
        { "corefine", r.CorefineSeconds },
        { "output", r.OutputSeconds } };
      json stages = json::array();
      for (const auto& stage : r.Stages)
      {
        stages.push_back({ { "stage", stage.Name },
          { "thread", stage.Thread },
          { "cpu_seconds", stage.CpuSeconds } });
      }
      facts["stages"] = stages;
    }
    facts["bounds"] = boundsJson(result);
    if (!this->Output.empty())
    {
      parallax::DataWriter::write(result, this->Output);
      facts["output"] = this->Output;
    }
    facts["total_seconds"] = secondsSince(start);
    if (this->Json)
    {
      printJson(out, facts);
    }
    else
    {
      out << (this->Tree.empty() ? facts["operation"].get<std::string>() : "CSG tree") << ": "
          << facts["triangles"].get<long long>() << " triangles, volume " << std::setprecision(10)
          << facts["volume"].get<double>() << ", "
          << (facts["closed"].get<bool>() ? "closed" : "NOT closed") << "\n";
    }
    return 0;
  }

private:
  CLI::App* App = nullptr;
  std::vector<std::string> Inputs;
  std::string Operation = "union";
  std::string Tree;
  std::string Output;
  bool Json = false;
  bool Fast = false;
  bool NoInputCheck = false;
  bool CheckResult = false;
};

class SplineCommand : public parallax::CliCommand
{
public:
  CLI::App* setup(CLI::App& app) override
  {
    this->App = app.add_subcommand("spline",
      "Tessellate bicubic Bezier / B-spline patches (a .bpt or .json control net, or the Utah "
      "teapot) into triangles with normals");
    this->App->add_option("input", this->Input, "Patch file (.bpt or .json)");
    this->App->add_flag("--teapot", this->Teapot, "Use the 32 Bezier patches of the Utah teapot");
    this->App->add_option("-r,--resolution", this->Resolution, "Quads per patch side")
      ->check(CLI::Range(1, 4096))
      ->capture_default_str();
    this->App->add_option(
      "-o,--output", this->Output, "Write the surface (" + surfaceExtensions + ")");
    this->App->add_flag("--json", this->Json, "Print the facts as JSON");
    return this->App;
  }

  int run(std::ostream& out, std::ostream&, parallax::Reporter&) override
  {
    if (this->Teapot == !this->Input.empty())
    {
      throw parallax::Error("spline", "give a patch file or --teapot (one of them)");
    }
    if (this->Output.empty() && !this->Json)
    {
      throw parallax::Error("spline", "nothing to do: give --output OUT and/or --json");
    }
    checkOutput(this->Output);
    const auto patches =
      this->Teapot ? parallax::utahTeapotPatches() : parallax::readSplinePatches(this->Input);
    const auto start = Clock::now();
    auto mesh = parallax::tessellatePatches(patches, this->Resolution);
    const double seconds = secondsSince(start);
    const parallax::MeshMeasures m = parallax::measureMesh(mesh);
    json facts = { { "source", this->Teapot ? std::string("teapot") : this->Input },
      { "patches", patches.size() },
      { "resolution", this->Resolution },
      { "points", mesh->GetNumberOfPoints() },
      { "triangles", mesh->GetNumberOfPolys() },
      { "area", m.Area },
      { "bounds", boundsJson(mesh) },
      { "seconds", seconds } };
    if (!this->Output.empty())
    {
      parallax::DataWriter::write(mesh, this->Output);
      facts["output"] = this->Output;
    }
    if (this->Json)
    {
      printJson(out, facts);
    }
    else
    {
      out << patches.size() << " patches at " << this->Resolution << " x " << this->Resolution
          << ": " << mesh->GetNumberOfPolys() << " triangles, area " << std::setprecision(8)
          << m.Area << "\n";
    }
    return 0;
  }

private:
  CLI::App* App = nullptr;
  std::string Input;
  bool Teapot = false;
  int Resolution = 8;
  std::string Output;
  bool Json = false;
};

class ImplicitCommand : public parallax::CliCommand
{
public:
  CLI::App* setup(CLI::App& app) override
  {
    this->App = app.add_subcommand("implicit",
      "Sample an implicit (functional) shape on a grid and contour it (f = 0) into a surface");
    this->App->add_option("shape", this->Shape, "Shape description: a .json file or JSON text")
      ->required();
    this->App
      ->add_option(
        "-r,--resolution", this->Resolution, "Grid cells along the longest side of the bounds")
      ->check(CLI::Range(4, 1024))
      ->capture_default_str();
    this->App->add_option("--bounds",
      this->Bounds,
      "Sampling box xmin,xmax,ymin,ymax,zmin,zmax (default: the shape's own, plus a margin)");
    this->App->add_option(
      "-o,--output", this->Output, "Write the surface (" + surfaceExtensions + ")");
    this->App->add_flag("--json", this->Json, "Print the facts as JSON");
    return this->App;
  }

  int run(std::ostream& out, std::ostream&, parallax::Reporter&) override
  {
    if (this->Output.empty() && !this->Json)
    {
      throw parallax::Error("implicit", "nothing to do: give --output OUT and/or --json");
    }
    checkOutput(this->Output);
    std::string text = this->Shape;
    std::string subject = "shape";
    const size_t first = text.find_first_not_of(" \t\r\n");
    if (first == std::string::npos || text[first] != '{')
    {
      std::ifstream in(this->Shape);
      if (!in)
      {
        throw parallax::Error(this->Shape, "no such file (and not JSON text)");
      }
      std::stringstream content;
      content << in.rdbuf();
      text = content.str();
      subject = this->Shape;
    }
    const auto shape = parallax::ImplicitShape::parse(text, subject);
    std::array<double, 6> box{};
    if (!this->Bounds.empty())
    {
      std::istringstream in(this->Bounds);
      std::string part;
      size_t k = 0;
      while (std::getline(in, part, ','))
      {
        char* end = nullptr;
        const double v = std::strtod(part.c_str(), &end);
        if (k >= 6 || end == part.c_str() || *end != '\0' || !std::isfinite(v))
        {
          k = 7;
          break;
        }
        box[k++] = v;
      }
      if (k != 6 || box[0] >= box[1] || box[2] >= box[3] || box[4] >= box[5])
      {
        throw parallax::Error("--bounds",
          "expected xmin,xmax,ymin,ymax,zmin,zmax (six numbers, min < max), got '" + this->Bounds +
            "'");
      }
    }
    const auto start = Clock::now();
    auto mesh = parallax::contourImplicitShape(
      shape, this->Resolution, this->Bounds.empty() ? nullptr : &box);
    const double seconds = secondsSince(start);
    const parallax::MeshMeasures m = parallax::measureMesh(mesh);
    json facts = { { "resolution", this->Resolution },
      { "points", mesh->GetNumberOfPoints() },
      { "triangles", m.Triangles },
      { "closed", m.closed() },
      { "volume", m.Volume },
      { "area", m.Area },
      { "bounds", boundsJson(mesh) },
      { "seconds", seconds } };
    if (!this->Output.empty())
    {
      parallax::DataWriter::write(mesh, this->Output);
      facts["output"] = this->Output;
    }
    if (this->Json)
    {
      printJson(out, facts);
    }
    else
    {
      out << "implicit surface: " << m.Triangles << " triangles, volume " << std::setprecision(8)
          << m.Volume << ", area " << m.Area << ", " << (m.closed() ? "closed" : "open") << "\n";
    }
    return 0;
  }

private:
  CLI::App* App = nullptr;
  std::string Shape;
  int Resolution = 64;
  std::string Bounds;
  std::string Output;
  bool Json = false;
};

const bool registeredCsg =
  parallax::registerCliCommand([] { return std::make_unique<CsgCommand>(); });
const bool registeredSpline =
  parallax::registerCliCommand([] { return std::make_unique<SplineCommand>(); });
const bool registeredImplicit =
  parallax::registerCliCommand([] { return std::make_unique<ImplicitCommand>(); });
// Filters, sources and "csg" scene objects for apply, render, filters, scene files.
const bool registeredExtensions =
  parallax::registerCliStartup([] { parallax::registerModelingExtensions(); });
} // namespace
