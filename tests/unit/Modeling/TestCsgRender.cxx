// SPDX-License-Identifier: GPL-3.0-or-later
// Offscreen (OSMesa) render of a scene with a "csg" object: it shows the same image as the
// scene with the tree's result computed separately (booleanOperation) and saved as a file,
// and the image changes with the operation (so the comparison can fail).
#include "pxCsgTree.h"
#include "pxDataWriter.h"
#include "pxHeadlessRenderer.h"
#include "pxImageComparison.h"
#include "pxMeshBoolean.h"
#include "pxModelingRegistration.h"
#include "pxScene.h"
#include "pxSceneFile.h"

#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <set>

using namespace parallax;

namespace
{
const char* SceneText = R"({
  "format": "parallax-scene", "version": 1,
  "background": [1, 1, 1],
  "camera": {"position": [3.2, 2.4, 4.0], "focal_point": [0.6, 0.6, 0.6]},
  "nodes": [{"name": "part", "material": {"color": [0.3, 0.5, 0.8]},
    "object": {"csg": {"op": "OPERATION", "children": [
      {"file": "cube_a.off"},
      {"primitive": "sphere", "center": [1, 1, 1], "radius": 0.6, "resolution": 48}]}}}]
})";

std::string sceneFor(const std::string& operation)
{
  std::string text = SceneText;
  text.replace(text.find("OPERATION"), 9, operation);
  return text;
}

std::size_t distinctColours(vtkImageData* image)
{
  auto* px = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  std::set<unsigned> colours;
  for (vtkIdType i = 0; i < px->GetNumberOfTuples(); ++i)
  {
    colours.insert((unsigned(px->GetValue(3 * i)) << 16) |
                   (unsigned(px->GetValue(3 * i + 1)) << 8) | px->GetValue(3 * i + 2));
  }
  return colours.size();
}
} // namespace

TEST(CsgRender, SceneCsgObjectLooksLikeTheSeparatelyComputedMesh)
{
  registerModelingExtensions();
  const std::string dir = std::string(PARALLAX_TEST_DATA_DIR) + "/Modeling";
  HeadlessRenderer renderer;
  RenderOptions options;
  options.Width = 320;
  options.Height = 240;
  Scene csg = SceneFile::parse(sceneFor("difference"), "csg.parallax.json", dir);
  auto image = renderer.render(csg, options);
  EXPECT_GT(distinctColours(image), 50u) << "the CSG render looks blank";

  // The same difference computed directly and shown from a file.
  Scene tree = SceneFile::parse(sceneFor("difference"), "csg.parallax.json", dir);
  const Node& node = tree.at(tree.roots()[0]);
  vtkSmartPointer<vtkPolyData> mesh =
    CsgTree::fromJson(node.Object.Description, "tree", dir).evaluate();
  const std::string file = std::string(PARALLAX_TEST_OUTPUT_DIR) + "/csg-render-difference.vtp";
  DataWriter::write(mesh, file);
  Scene fromFile = csg;
  Node& shown = fromFile.at(fromFile.roots()[0]);
  shown.Object = ObjectSpec();
  shown.Object.Type = ObjectSpec::Kind::File;
  shown.Object.File = file;
  auto reference = renderer.render(fromFile, options);
  EXPECT_LT(ImageComparison::difference(image, reference), 0.02);

  // Another operation gives a visibly different picture.
  auto union_ =
    renderer.render(SceneFile::parse(sceneFor("union"), "u.parallax.json", dir), options);
  EXPECT_GT(ImageComparison::difference(image, union_), ImageComparison::Threshold);
}
