// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxCsgTree_h
#define pxCsgTree_h

#include "ParallaxModelingModule.h"
#include "pxMeshBoolean.h"

#include <vtkSmartPointer.h>

#include <memory>
#include <string>
#include <vector>

class vtkPolyData;

namespace parallax
{
class Reporter;

/**
 * A CSG tree: inner nodes are an operation with exactly two children, leaves are mesh files
 * or procedural primitives; any node may carry a transform. The JSON form (documented in
 * docs/user/modeling.md) is either a bare node or {"format": "parallax-csg", "version": 1,
 * "root": node}:
 *
 *   {"op": "difference", "children": [
 *      {"primitive": "box", "center": [0,0,0], "size": [2,2,2]},
 *      {"primitive": "sphere", "center": [1,1,1], "radius": 1.2, "resolution": 48}]}
 *
 * Leaves: {"file": "part.stl"} (relative to the tree's folder; any surface format of the
 * reader registry), {"primitive": "sphere", "center", "radius", "resolution"},
 * {"primitive": "box", "center", "size"}, {"primitive": "cylinder", "center", "radius",
 * "height", "resolution"} (axis z). Transforms: "transform": {"translate": [x,y,z],
 * "rotate": [rx,ry,rz] (degrees), "scale": [sx,sy,sz]}, applied as T * Rz * Ry * Rx * S
 * (pxTransform.h) to the node's result.
 *
 * The scene loader calls CsgTree::fromJson with the text of a scene node's "csg" value and
 * the scene's folder, then evaluate().
 */
class PARALLAXMODELING_EXPORT CsgTree
{
public:
  /** Parse; subject names the source in errors, baseDirectory resolves relative files. */
  static CsgTree fromJson(const std::string& jsonText,
    const std::string& subject,
    const std::string& baseDirectory);
  /**
   * The tree's JSON text with every relative "file" leaf rewritten from fromDirectory to
   * toDirectory (so a scene saved elsewhere still names the same files); absolute names and
   * everything else are kept. Text that is not JSON is returned unchanged.
   */
  static std::string rebaseFiles(const std::string& jsonText,
    const std::string& fromDirectory,
    const std::string& toDirectory);
  /** Read and parse a .json file (files relative to its folder). */
  static CsgTree load(const std::string& path);

  /**
   * Evaluate bottom-up with booleanOperation; errors name the tree, the JSON path of the
   * node and the problem. Progress messages go to reporter (may be null).
   */
  vtkSmartPointer<vtkPolyData> evaluate(Reporter* reporter = nullptr,
    const BooleanOptions& options = BooleanOptions()) const;

  int operationCount() const;
  int leafCount() const;
  /** The absolute paths of the file leaves (for watching and packaging). */
  std::vector<std::string> files() const;

  struct Node; ///< opaque; defined in pxCsgTree.cxx

private:
  std::shared_ptr<const Node> Root;
  std::string Subject;
};

/** A closed triangulated primitive as used by CSG leaves: "sphere", "box" or "cylinder". */
PARALLAXMODELING_EXPORT vtkSmartPointer<vtkPolyData> makeCsgSphere(const double center[3],
  double radius,
  int resolution);
PARALLAXMODELING_EXPORT vtkSmartPointer<vtkPolyData> makeCsgBox(const double center[3],
  const double size[3]);
PARALLAXMODELING_EXPORT vtkSmartPointer<vtkPolyData> makeCsgCylinder(const double center[3],
  double radius,
  double height,
  int resolution);
} // namespace parallax

#endif
