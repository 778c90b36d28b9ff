// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxRegionOctree.h"

#include "pxError.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace parallax
{
const char* octreeStateName(OctreeState state)
{
  switch (state)
  {
    case OctreeState::White:
      return "white";
    case OctreeState::Black:
      return "black";
    case OctreeState::Partial:
      return "partial";
  }
  return "?";
}

OctreeBox cubicDomain(const double bounds[6], double padding)
{
  double extent = 0;
  for (int a = 0; a < 3; ++a)
  {
    extent = std::max(extent, bounds[2 * a + 1] - bounds[2 * a]);
  }
  if (!(extent > 0))
  {
    extent = 1.0;
  }
  const double half = 0.5 * extent * (1.0 + padding);
  OctreeBox box;
  for (int a = 0; a < 3; ++a)
  {
    const double c = 0.5 * (bounds[2 * a] + bounds[2 * a + 1]);
    box.Min[static_cast<std::size_t>(a)] = c - half;
    box.Max[static_cast<std::size_t>(a)] = c + half;
  }
  return box;
}

namespace
{
using V3 = std::array<double, 3>;

V3 sub(const V3& a, const V3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
V3 cross(const V3& a, const V3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
double dot(const V3& a, const V3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/**
 * Whether triangle (a,b,c) may meet the open interior of box. The box-axis tests are exact
 * (plain comparisons); the others are separations by more than a rounding tolerance, so
 * "true" may be returned for a triangle that only touches: the box then becomes partial,
 * which keeps the volume bounds valid.
 */
bool triangleMeetsOpenBox(const V3& a, const V3& b, const V3& c, const OctreeBox& box)
{
  for (std::size_t k = 0; k < 3; ++k)
  {
    const double lo = std::min({ a[k], b[k], c[k] });
    const double hi = std::max({ a[k], b[k], c[k] });
    if (hi <= box.Min[k] || lo >= box.Max[k])
    {
      return false;
    }
  }
  V3 centre;
  V3 half;
  for (std::size_t k = 0; k < 3; ++k)
  {
    centre[k] = 0.5 * (box.Min[k] + box.Max[k]);
    half[k] = 0.5 * (box.Max[k] - box.Min[k]);
  }
  const V3 v0 = sub(a, centre);
  const V3 v1 = sub(b, centre);
  const V3 v2 = sub(c, centre);
  double scale = std::max({ half[0], half[1], half[2] });
  for (const V3* v : { &v0, &v1, &v2 })
  {
    for (std::size_t k = 0; k < 3; ++k)
    {
      scale = std::max(scale, std::abs((*v)[k]));
    }
  }
  constexpr double relTol = 1e-10;
  const V3 e[3] = { sub(v1, v0), sub(v2, v1), sub(v0, v2) };
  // Triangle normal.
  {
    const V3 n = cross(e[0], e[1]);
    const double r = half[0] * std::abs(n[0]) + half[1] * std::abs(n[1]) + half[2] * std::abs(n[2]);
    const double s = dot(n, v0);
    const double tol = relTol * scale * (std::abs(n[0]) + std::abs(n[1]) + std::abs(n[2]));
    if (std::abs(s) > r + tol)
    {
      return false;
    }
  }
  // Nine edge x box-axis directions.
  for (const V3& edge : e)
  {
    for (std::size_t k = 0; k < 3; ++k)
    {
      V3 axis{ 0, 0, 0 };
      axis[k] = 1;
      const V3 d = cross(edge, axis);
      const double p0 = dot(d, v0);
      const double p1 = dot(d, v1);
      const double p2 = dot(d, v2);
      const double r =
        half[0] * std::abs(d[0]) + half[1] * std::abs(d[1]) + half[2] * std::abs(d[2]);
      const double tol = relTol * scale * (std::abs(d[0]) + std::abs(d[1]) + std::abs(d[2]));
      if (std::min({ p0, p1, p2 }) > r + tol || std::max({ p0, p1, p2 }) < -r - tol)
      {
        return false;
      }
    }
  }
  return true;
}
} // namespace

// ---------------------------------------------------------------------------------------------
MeshRegionClassifier::MeshRegionClassifier(const TriangleMesh& mesh, const std::string& subject)
  : Mesh(mergeCoincidentPoints(mesh))
{
  this->Inside = std::make_unique<MeshInsideTest>(this->Mesh, subject);
}

MeshRegionClassifier::~MeshRegionClassifier() = default;

double MeshRegionClassifier::enclosedVolume() const
{
  double six = 0;
  const auto& p = this->Mesh.Points;
  for (std::size_t t = 0; t < this->Mesh.numberOfTriangles(); ++t)
  {
    const auto* a = &p[3 * static_cast<std::size_t>(this->Mesh.Triangles[3 * t])];
    const auto* b = &p[3 * static_cast<std::size_t>(this->Mesh.Triangles[3 * t + 1])];
    const auto* c = &p[3 * static_cast<std::size_t>(this->Mesh.Triangles[3 * t + 2])];
    six += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
           a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return std::abs(six) / 6.0;
}

OctreeState MeshRegionClassifier::classify(const OctreeBox& box,
  const std::vector<std::int64_t>* parentCandidates,
  std::vector<std::int64_t>& childCandidates)
{
  childCandidates.clear();
  const auto& p = this->Mesh.Points;
  auto vertex = [&](std::int64_t t, int k)
  {
    const std::size_t i =
      3 * static_cast<std::size_t>(
            this->Mesh.Triangles[3 * static_cast<std::size_t>(t) + static_cast<std::size_t>(k)]);
    return V3{ p[i], p[i + 1], p[i + 2] };
  };
  auto test = [&](std::int64_t t)
  {
    if (triangleMeetsOpenBox(vertex(t, 0), vertex(t, 1), vertex(t, 2), box))
    {
      childCandidates.push_back(t);
    }
  };
  if (parentCandidates)
  {
    for (std::int64_t t : *parentCandidates)
    {
      test(t);
    }
  }
  else
  {
    const auto n = static_cast<std::int64_t>(this->Mesh.numberOfTriangles());
    for (std::int64_t t = 0; t < n; ++t)
    {
      test(t);
    }
  }
  if (!childCandidates.empty())
  {
    return OctreeState::Partial;
  }
  const double centre[3] = { 0.5 * (box.Min[0] + box.Max[0]),
    0.5 * (box.Min[1] + box.Max[1]),
    0.5 * (box.Min[2] + box.Max[2]) };
  switch (this->Inside->side(centre))
  {
    case MeshInsideTest::Side::Inside:
      return OctreeState::Black;
    case MeshInsideTest::Side::Outside:
      return OctreeState::White;
    case MeshInsideTest::Side::Boundary:
      break;
  }
  return OctreeState::Partial;
}

// ---------------------------------------------------------------------------------------------
ImageRegionClassifier::ImageRegionClassifier(const std::array<int, 3>& dims,
  const std::array<double, 3>& origin,
  const std::array<double, 3>& spacing,
  const std::function<double(std::int64_t)>& value,
  double threshold)
  : Dims(dims)
  , Origin(origin)
  , Spacing(spacing)
{
  for (std::size_t a = 0; a < 3; ++a)
  {
    if (dims[a] < 1)
    {
      throw Error("image", "has no voxels");
    }
    if (!(spacing[a] > 0))
    {
      throw Error("image", "spacing must be positive");
    }
  }
  const int largest = std::max({ dims[0], dims[1], dims[2] });
  while ((1 << this->Levels) < largest)
  {
    ++this->Levels;
  }
  const std::size_t nx = static_cast<std::size_t>(dims[0]) + 1;
  const std::size_t ny = static_cast<std::size_t>(dims[1]) + 1;
  const std::size_t nz = static_cast<std::size_t>(dims[2]) + 1;
  const std::size_t total = static_cast<std::size_t>(dims[0]) * static_cast<std::size_t>(dims[1]) *
                            static_cast<std::size_t>(dims[2]);
  if (total > std::numeric_limits<std::uint32_t>::max())
  {
    throw Error("image", "too many voxels for the region octree (more than 2^32)");
  }
  this->Prefix.assign(nx * ny * nz, 0);
  auto at = [&](std::size_t i, std::size_t j, std::size_t k) -> std::uint32_t&
  { return this->Prefix[(k * ny + j) * nx + i]; };
  std::int64_t id = 0;
  for (std::size_t k = 1; k < nz; ++k)
  {
    for (std::size_t j = 1; j < ny; ++j)
    {
      for (std::size_t i = 1; i < nx; ++i, ++id)
      {
        const std::uint32_t inside = value(id) >= threshold ? 1u : 0u;
        at(i, j, k) = inside + at(i - 1, j, k) + at(i, j - 1, k) + at(i, j, k - 1) -
                      at(i - 1, j - 1, k) - at(i - 1, j, k - 1) - at(i, j - 1, k - 1) +
                      at(i - 1, j - 1, k - 1);
      }
    }
  }
}

OctreeBox ImageRegionClassifier::domain() const
{
  OctreeBox box;
  const double side = static_cast<double>(1 << this->Levels);
  for (std::size_t a = 0; a < 3; ++a)
  {
    box.Min[a] = this->Origin[a] - 0.5 * this->Spacing[a];
    box.Max[a] = box.Min[a] + (a == 2 && this->Dims[2] == 1 ? 1.0 : side) * this->Spacing[a];
  }
  return box;
}

double ImageRegionClassifier::insideMeasure() const
{
  const double voxel =
    this->Spacing[0] * this->Spacing[1] * (this->Dims[2] == 1 ? 1.0 : this->Spacing[2]);
  return voxel * static_cast<double>(this->Prefix.back());
}

std::int64_t ImageRegionClassifier::count(const std::array<std::int64_t, 3>& lo,
  const std::array<std::int64_t, 3>& hi) const
{
  const auto nx = static_cast<std::int64_t>(this->Dims[0]) + 1;
  const auto ny = static_cast<std::int64_t>(this->Dims[1]) + 1;
  auto at = [&](std::int64_t i, std::int64_t j, std::int64_t k) -> std::int64_t
  {
    return static_cast<std::int64_t>(this->Prefix[static_cast<std::size_t>((k * ny + j) * nx + i)]);
  };
  return at(hi[0], hi[1], hi[2]) - at(lo[0], hi[1], hi[2]) - at(hi[0], lo[1], hi[2]) -
         at(hi[0], hi[1], lo[2]) + at(lo[0], lo[1], hi[2]) + at(lo[0], hi[1], lo[2]) +
         at(hi[0], lo[1], lo[2]) - at(lo[0], lo[1], lo[2]);
}

OctreeState ImageRegionClassifier::classify(const OctreeBox& box,
  const std::vector<std::int64_t>* /*parentCandidates*/,
  std::vector<std::int64_t>& childCandidates)
{
  childCandidates.clear();
  const OctreeBox d = this->domain();
  std::array<std::int64_t, 3> lo{};
  std::array<std::int64_t, 3> hi{};
  std::array<std::int64_t, 3> clo{};
  std::array<std::int64_t, 3> chi{};
  std::int64_t cells = 1;
  bool clipped = false;
  for (std::size_t a = 0; a < 3; ++a)
  {
    lo[a] = std::llround((box.Min[a] - d.Min[a]) / this->Spacing[a]);
    hi[a] = std::llround((box.Max[a] - d.Min[a]) / this->Spacing[a]);
    if (a == 2 && this->Dims[2] == 1)
    {
      lo[a] = 0;
      hi[a] = 1;
    }
    cells *= hi[a] - lo[a];
    clo[a] = std::clamp<std::int64_t>(lo[a], 0, this->Dims[a]);
    chi[a] = std::clamp<std::int64_t>(hi[a], 0, this->Dims[a]);
    clipped = clipped || clo[a] != lo[a] || chi[a] != hi[a];
  }
  const std::int64_t inside =
    (chi[0] > clo[0] && chi[1] > clo[1] && chi[2] > clo[2]) ? this->count(clo, chi) : 0;
  if (inside == 0)
  {
    return OctreeState::White;
  }
  if (!clipped && inside == cells)
  {
    return OctreeState::Black;
  }
  return OctreeState::Partial;
}

// ---------------------------------------------------------------------------------------------
ImplicitRegionClassifier::ImplicitRegionClassifier(std::function<double(const double p[3])> f,
  double lipschitz,
  int dimension)
  : F(std::move(f))
  , Lipschitz(lipschitz)
  , Dimension(dimension)
{
  if (!(lipschitz > 0) || !std::isfinite(lipschitz))
  {
    throw Error("implicit function", "the Lipschitz bound must be a positive number");
  }
  if (dimension != 2 && dimension != 3)
  {
    throw Error("implicit function", "dimension must be 2 or 3");
  }
}

OctreeState ImplicitRegionClassifier::classify(const OctreeBox& box,
  const std::vector<std::int64_t>* /*parentCandidates*/,
  std::vector<std::int64_t>& childCandidates)
{
  childCandidates.clear();
  double c[3];
  double h2 = 0;
  for (std::size_t a = 0; a < 3; ++a)
  {
    c[a] = 0.5 * (box.Min[a] + box.Max[a]);
    const double h = 0.5 * (box.Max[a] - box.Min[a]);
    if (a < 2 || this->Dimension == 3)
    {
      h2 += h * h;
    }
  }
  const double fc = this->F(c);
  if (std::isnan(fc))
  {
    throw Error("implicit function", "returned NaN");
  }
  const double bound = this->Lipschitz * std::sqrt(h2);
  OctreeState state =
    fc > bound ? OctreeState::White : (fc < -bound ? OctreeState::Black : OctreeState::Partial);
  if (state != OctreeState::Partial)
  {
    // A wrong Lipschitz bound shows up as corners of the other sign: stay on the safe side.
    const int corners = this->Dimension == 3 ? 8 : 4;
    for (int k = 0; k < corners; ++k)
    {
      const double p[3] = { (k & 1) ? box.Max[0] : box.Min[0],
        (k & 2) ? box.Max[1] : box.Min[1],
        this->Dimension == 2 ? c[2] : ((k & 4) ? box.Max[2] : box.Min[2]) };
      const double fp = this->F(p);
      if ((state == OctreeState::White) != (fp > 0))
      {
        return OctreeState::Partial;
      }
    }
  }
  return state;
}

// ---------------------------------------------------------------------------------------------
double RegionOctree::measure(const OctreeBox& box) const
{
  double m = (box.Max[0] - box.Min[0]) * (box.Max[1] - box.Min[1]);
  if (this->Dimension == 3)
  {
    m *= box.Max[2] - box.Min[2];
  }
  return m;
}

PointRegionClassifier::PointRegionClassifier(const double* xyz, std::size_t n)
  : Points(xyz, xyz + 3 * n)
{
  for (double v : this->Points)
  {
    if (!std::isfinite(v))
    {
      throw Error("point cloud", "has a point with a non-finite coordinate");
    }
  }
}

OctreeState PointRegionClassifier::classify(const OctreeBox& box,
  const std::vector<std::int64_t>* parentCandidates,
  std::vector<std::int64_t>& childCandidates)
{
  childCandidates.clear();
  auto inside = [&](std::int64_t i)
  {
    const double* p = &this->Points[3 * static_cast<std::size_t>(i)];
    return p[0] >= box.Min[0] && p[0] <= box.Max[0] && p[1] >= box.Min[1] && p[1] <= box.Max[1] &&
           p[2] >= box.Min[2] && p[2] <= box.Max[2];
  };
  if (parentCandidates)
  {
    for (std::int64_t i : *parentCandidates)
    {
      if (inside(i))
      {
        childCandidates.push_back(i);
      }
    }
  }
  else
  {
    const auto n = static_cast<std::int64_t>(this->size());
    for (std::int64_t i = 0; i < n; ++i)
    {
      if (inside(i))
      {
        childCandidates.push_back(i);
      }
    }
  }
  return childCandidates.empty() ? OctreeState::White : OctreeState::Partial;
}

void RegionOctree::build(const OctreeBox& domain, int maxDepth, RegionClassifier& classifier)
{
  if (maxDepth < 0 || maxDepth > 30)
  {
    throw Error("octree", "the depth must be between 0 and 30, not " + std::to_string(maxDepth));
  }
  for (std::size_t a = 0; a < 3; ++a)
  {
    if (!(domain.Max[a] > domain.Min[a]) || !std::isfinite(domain.Min[a]) ||
        !std::isfinite(domain.Max[a]))
    {
      throw Error("octree", "the domain box is empty or not finite");
    }
  }
  this->Dimension = classifier.dimension();
  this->Nodes.clear();
  this->Stats = RegionOctreeStatistics();
  const int children = this->childrenPerNode();

  std::vector<std::vector<std::int64_t>> candidates;
  Node root;
  root.Box = domain;
  candidates.emplace_back();
  root.State = classifier.classify(root.Box, nullptr, candidates[0]);
  this->Nodes.push_back(root);

  for (std::size_t i = 0; i < this->Nodes.size(); ++i)
  {
    if (this->Nodes[i].State != OctreeState::Partial || this->Nodes[i].Level >= maxDepth)
    {
      std::vector<std::int64_t>().swap(candidates[i]);
      continue;
    }
    const Node parent = this->Nodes[i];
    const std::vector<std::int64_t> parentList = std::move(candidates[i]);
    std::vector<std::int64_t>().swap(candidates[i]);
    this->Nodes[i].FirstChild = static_cast<std::int64_t>(this->Nodes.size());
    std::array<double, 3> mid;
    for (std::size_t a = 0; a < 3; ++a)
    {
      mid[a] = 0.5 * (parent.Box.Min[a] + parent.Box.Max[a]);
    }
    for (int c = 0; c < children; ++c)
    {
      Node child;
      child.Level = static_cast<std::uint8_t>(parent.Level + 1);
      child.Box = parent.Box;
      for (std::size_t a = 0; a < static_cast<std::size_t>(this->Dimension); ++a)
      {
        if (c & (1 << a))
        {
          child.Box.Min[a] = mid[a];
        }
        else
        {
          child.Box.Max[a] = mid[a];
        }
      }
      candidates.emplace_back();
      child.State = classifier.classify(child.Box, &parentList, candidates.back());
      this->Nodes.push_back(child);
    }
  }

  auto& s = this->Stats;
  s.Nodes = static_cast<std::int64_t>(this->Nodes.size());
  s.DomainVolume = this->measure(domain);
  for (const Node& n : this->Nodes)
  {
    s.Depth = std::max<int>(s.Depth, n.Level);
    if (n.FirstChild >= 0)
    {
      continue;
    }
    const double m = this->measure(n.Box);
    switch (n.State)
    {
      case OctreeState::White:
        ++s.WhiteLeaves;
        break;
      case OctreeState::Black:
        ++s.BlackLeaves;
        s.BlackVolume += m;
        break;
      case OctreeState::Partial:
        ++s.PartialLeaves;
        s.PartialVolume += m;
        break;
    }
  }
}
} // namespace parallax
