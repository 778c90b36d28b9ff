// SPDX-License-Identifier: GPL-3.0-or-later
// `parallax collide A B [--poses POSES.csv] [--json]`: exact collision of two meshes, A moved
// by each pose (y = R x + t) while B stays fixed.
#include "pxCliCommand.h"
#include "pxCollisionMesh.h"
#include "pxError.h"
#include "pxMeshFile.h"
#include "pxNarrowPhase.h"
#include "pxReporter.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace
{
const char* const PoseHeader = "i,tx,ty,tz,r00,r01,r02,r10,r11,r12,r20,r21,r22";

std::string trim(const std::string& s)
{
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos)
  {
    return "";
  }
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

struct PoseRow
{
  long long Index = 0;
  parallax::Pose Where;
};

std::vector<PoseRow> readPoses(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
  {
    throw parallax::Error(path, errno == ENOENT ? "no such file" : "cannot open the file");
  }
  std::string line;
  std::size_t number = 0;
  if (!std::getline(in, line))
  {
    throw parallax::Error(
      path, "the file is empty (expected the header " + std::string(PoseHeader) + ")");
  }
  ++number;
  std::string header;
  for (char c : line)
  {
    if (c != ' ' && c != '\t' && c != '\r')
    {
      header += c;
    }
  }
  if (header != PoseHeader)
  {
    throw parallax::Error(path, "line 1: expected the header " + std::string(PoseHeader));
  }
  std::vector<PoseRow> rows;
  while (std::getline(in, line))
  {
    ++number;
    if (trim(line).empty())
    {
      continue;
    }
    const std::string where = "line " + std::to_string(number) + ": ";
    std::vector<std::string> fields;
    std::stringstream stream(line);
    std::string field;
    while (std::getline(stream, field, ','))
    {
      fields.push_back(trim(field));
    }
    if (fields.size() != 13)
    {
      throw parallax::Error(
        path, where + "expected 13 values, found " + std::to_string(fields.size()));
    }
    double values[13];
    for (int k = 0; k < 13; ++k)
    {
      const std::string& f = fields[static_cast<std::size_t>(k)];
      char* end = nullptr;
      values[k] = std::strtod(f.c_str(), &end);
      if (f.empty() || *end != '\0' || !std::isfinite(values[k]))
      {
        throw parallax::Error(path, where + "'" + f + "' is not a finite number");
      }
    }
    PoseRow row;
    row.Index = static_cast<long long>(values[0]);
    if (static_cast<double>(row.Index) != values[0])
    {
      throw parallax::Error(path, where + "i must be an integer");
    }
    row.Where.T = { values[1], values[2], values[3] };
    for (int k = 0; k < 9; ++k)
    {
      row.Where.R[static_cast<std::size_t>(k)] = values[4 + k];
    }
    const double error = row.Where.orthonormalityError();
    if (error > 1e-6)
    {
      std::ostringstream reason;
      reason << where << "R is not a rotation (R^T R differs from I by " << error << ")";
      throw parallax::Error(path, reason.str());
    }
    rows.push_back(row);
  }
  if (rows.empty())
  {
    throw parallax::Error(path, "no poses after the header");
  }
  return rows;
}

void reportDegenerate(const parallax::CollisionMesh& mesh, parallax::Reporter& reporter)
{
  const auto& bad = mesh.degenerateTriangles();
  if (bad.empty())
  {
    return;
  }
  std::string list;
  for (std::size_t i = 0; i < bad.size() && i < 10; ++i)
  {
    list += (i ? ", " : "") + std::to_string(bad[i]);
  }
  reporter.warning(mesh.name() + ": " + std::to_string(bad.size()) +
                   " degenerate triangles (collinear corners) left out of the test: " + list +
                   (bad.size() > 10 ? ", ..." : ""));
}

class CollideCommand : public parallax::CliCommand
{
public:
  CLI::App* setup(CLI::App& app) override
  {
    CLI::App* c = app.add_subcommand("collide",
      "Exact collision of mesh A (moved by each pose) with mesh B: intersecting triangle pairs "
      "and containment (CGAL predicates)");
    c->add_option("a", this->A, "Mesh A (.off, .obj, .ply, .stl, .vtp, ...)")->required();
    c->add_option("b", this->B, "Mesh B, fixed")->required();
    c->add_option("--poses",
      this->Poses,
      "CSV with the header i,tx,ty,tz,r00,...,r22: each row moves A by y = R x + t");
    c->add_flag("--json", this->Json, "Print a JSON list of {i, collide, pairs, contained}");
    return c;
  }

  int run(std::ostream& out, std::ostream&, parallax::Reporter& reporter) override
  {
    std::vector<PoseRow> rows;
    if (this->Poses.empty())
    {
      rows.push_back(PoseRow{});
    }
    else
    {
      rows = readPoses(this->Poses);
    }
    const parallax::CollisionMesh a(parallax::readTriangleMesh(this->A), this->A);
    const parallax::CollisionMesh b(parallax::readTriangleMesh(this->B), this->B);
    reportDegenerate(a, reporter);
    reportDegenerate(b, reporter);
    nlohmann::json list = nlohmann::json::array();
    if (!this->Json)
    {
      out << "i,collide,pairs,contained\n";
    }
    for (const PoseRow& row : rows)
    {
      const parallax::MeshContact c =
        parallax::collide(a, row.Where, b, parallax::Pose::identity());
      const bool contained = c.Kind == parallax::ContactKind::FirstInsideSecond ||
                             c.Kind == parallax::ContactKind::SecondInsideFirst;
      if (this->Json)
      {
        list.push_back({ { "i", row.Index },
          { "collide", c.Collide ? 1 : 0 },
          { "pairs", c.TrianglePairs.size() },
          { "contained", contained ? 1 : 0 } });
      }
      else
      {
        out << row.Index << ',' << (c.Collide ? 1 : 0) << ',' << c.TrianglePairs.size() << ','
            << (contained ? 1 : 0) << '\n';
      }
    }
    if (this->Json)
    {
      out << list.dump(2) << '\n';
    }
    return 0;
  }

private:
  std::string A;
  std::string B;
  std::string Poses;
  bool Json = false;
};

const bool registered =
  parallax::registerCliCommand([] { return std::make_unique<CollideCommand>(); });
} // namespace
