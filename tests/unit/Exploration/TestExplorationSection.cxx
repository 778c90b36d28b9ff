// SPDX-License-Identifier: GPL-3.0-or-later
// The per-node "exploration" section (colouring, volume, slices saved in the scene file),
// oblique slices, window/level and edited transfer functions.
#include "pxError.h"
#include "pxExplorationSection.h"
#include "pxImageSlice.h"
#include "pxScene.h"
#include "pxSceneFile.h"
#include "pxVolumePresets.h"

#include <vtkColorTransferFunction.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkVolumeProperty.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace parallax;

namespace
{
double g(double x, double y, double z)
{
  return 2 * x + 3 * y - z + 1;
}

/** g on a 9 x 7 x 5 grid, spacing (0.5, 1, 2), origin (1, -1, 0). */
vtkSmartPointer<vtkImageData> linearImage()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(9, 7, 5);
  image->SetSpacing(0.5, 1, 2);
  image->SetOrigin(1, -1, 0);
  vtkNew<vtkDoubleArray> values;
  values->SetName("g");
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    double p[3];
    image->GetPoint(i, p);
    values->InsertNextValue(g(p[0], p[1], p[2]));
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

ExplorationSection fullSection()
{
  ExplorationSection s;
  s.ColorBy = "point:Intensity:0";
  s.ColorMap = "inferno";
  s.Range = std::array<double, 2>{ 1.0, 255.0 };
  s.LogScale = true;
  s.ScalarBar = false;
  s.Volume = true;
  s.VolumePreset = "ct-bone";
  TransferFunctionPreset tf;
  tf.Name = "custom";
  tf.Colors = { { 0, 0, 0, 0 }, { 100, 1, 0.5, 0.25 } };
  tf.Opacities = { { 0, 0 }, { 50, 0.2 }, { 100, 1 } };
  s.Transfer = tf;
  SliceSpec z;
  z.Axis = 2;
  z.Position = 40.25;
  SliceSpec o;
  o.Oblique = true;
  o.Origin = { 1, 2, 3 };
  o.Normal = { 0, 1, 1 };
  s.Slices = { z, o };
  s.WindowLevel = std::array<double, 2>{ 400, 40 };
  return s;
}
} // namespace

TEST(ExplorationSection, JsonRoundTrip)
{
  const ExplorationSection s = fullSection();
  const ExplorationSection back = ExplorationSection::fromJson(s.toJson(), "test");
  EXPECT_EQ(back.ColorBy, "point:Intensity:0");
  EXPECT_EQ(back.ColorMap, "inferno");
  ASSERT_TRUE(back.Range);
  EXPECT_EQ((*back.Range)[1], 255.0);
  EXPECT_TRUE(back.LogScale);
  EXPECT_FALSE(back.ScalarBar);
  EXPECT_TRUE(back.Volume);
  ASSERT_TRUE(back.Transfer);
  EXPECT_EQ(back.Transfer->Opacities.size(), 3u);
  EXPECT_EQ(back.Transfer->Colors[1][2], 0.5);
  ASSERT_EQ(back.Slices.size(), 2u);
  EXPECT_EQ(back.Slices[0], s.Slices[0]);
  EXPECT_EQ(back.Slices[1], s.Slices[1]);
  ASSERT_TRUE(back.WindowLevel);
  EXPECT_EQ((*back.WindowLevel)[0], 400.0);
  EXPECT_EQ((*back.WindowLevel)[1], 40.0);
  EXPECT_TRUE(back == s);
  EXPECT_TRUE(ExplorationSection().empty());
  EXPECT_EQ(ExplorationSection().toJson(), "{}");

  const ExplorationView v = back.view();
  ASSERT_EQ(v.Slices.size(), 2u);
  EXPECT_EQ(v.Slices[0], "z:40.25");
  EXPECT_EQ(SliceSpec::parse(v.Slices[1]), s.Slices[1]);
  EXPECT_TRUE(v.needsData());
}

TEST(ExplorationSection, MalformedSectionsNameTheKey)
{
  auto message = [](const std::string& text)
  {
    try
    {
      ExplorationSection::fromJson(text, "scene.parallax.json: 'head' exploration");
    }
    catch (const Error& e)
    {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("{\"colour\": 1}").find("\"colour\": unknown key"), std::string::npos);
  EXPECT_NE(message("{\"range\": [5, 1]}").find("minimum must be below"), std::string::npos);
  EXPECT_NE(message("{\"range\": [5]}").find("array of 2 numbers"), std::string::npos);
  EXPECT_NE(message("{\"window\": 10}").find("go together"), std::string::npos);
  EXPECT_NE(message("{\"window\": -1, \"level\": 0}").find("\"window\": must be positive"),
    std::string::npos);
  EXPECT_NE(message("{\"volume_preset\": \"pet\"}").find("unknown transfer function preset"),
    std::string::npos);
  EXPECT_NE(message("{\"slices\": [{\"axis\": \"w\", \"position\": 1}]}").find("slices/0/axis"),
    std::string::npos);
  EXPECT_NE(
    message("{\"slices\": [{\"origin\": [0,0,0], \"normal\": [0,0,0]}]}").find("must not be zero"),
    std::string::npos);
  EXPECT_NE(message("{\"transfer_function\": {\"colors\": [[0, 2, 0, 0]], \"opacities\": "
                    "[[0, 1]]}}")
              .find("r, g, b between 0 and 1"),
    std::string::npos);
  EXPECT_NE(message("[1, 2]").find("must be an object"), std::string::npos);
  EXPECT_NE(message("{").find("not valid JSON"), std::string::npos);
  EXPECT_EQ(
    message("{\"volume\": \"yes\"}").rfind("scene.parallax.json: 'head' exploration", 0), 0u);
}

TEST(ExplorationSection, SavedInTheSceneFile)
{
  Scene scene;
  Node node;
  node.Name = "head";
  node.Object.Type = ObjectSpec::Kind::Source;
  node.Object.Source = "sphere";
  node.Sections[ExplorationSection::Key] = fullSection().toJson();
  scene.add(node);
  Node plain;
  plain.Name = "plain";
  scene.add(plain);
  const std::string text = SceneFile::serialize(scene, "");
  EXPECT_NE(text.find("\"exploration\""), std::string::npos);
  EXPECT_NE(text.find("\"color_by\": \"point:Intensity:0\""), std::string::npos);
  const Scene back = SceneFile::parse(text, "test.parallax.json", "");
  const Node& head = back.at(back.roots().at(0));
  ASSERT_EQ(head.Sections.count("exploration"), 1u);
  EXPECT_TRUE(ExplorationSection::of(head) == fullSection());
  EXPECT_TRUE(back.at(back.roots().at(1)).Sections.empty());
  EXPECT_TRUE(ExplorationSection::of(back.at(back.roots().at(1))).empty());
  // Still strict about other keys, and the section must be an object.
  const std::string head1 = "{\"format\": \"parallax-scene\", \"version\": 1, \"nodes\": [";
  EXPECT_THROW(SceneFile::parse(head1 + "{\"name\": \"a\", \"explore\": {}}]}", "t", ""), Error);
  EXPECT_THROW(SceneFile::parse(head1 + "{\"name\": \"a\", \"exploration\": 3}]}", "t", ""), Error);
}

TEST(ObliqueSlice, ParseAndCutInterpolatesLinearly)
{
  const SliceSpec s = SliceSpec::parse("oblique:3,2,4:1,1,1");
  EXPECT_TRUE(s.Oblique);
  EXPECT_EQ(SliceSpec::parse(s.toString()), s);
  double origin[3], normal[3];
  s.plane(origin, normal);
  EXPECT_NEAR(normal[0], 1 / std::sqrt(3.0), 1e-15);
  auto image = linearImage();
  vtkSmartPointer<vtkPolyData> cut = s.cut(image);
  ASSERT_GT(cut->GetNumberOfPoints(), 10);
  vtkDataArray* values = cut->GetPointData()->GetArray("g");
  ASSERT_NE(values, nullptr);
  for (vtkIdType i = 0; i < cut->GetNumberOfPoints(); ++i)
  {
    double p[3];
    cut->GetPoint(i, p);
    // On the plane x + y + z = 9, and the value is g there (g is linear, so exact).
    EXPECT_NEAR(p[0] + p[1] + p[2], 9.0, 1e-5);
    EXPECT_NEAR(values->GetTuple1(i), g(p[0], p[1], p[2]), 1e-4);
  }
  EXPECT_THROW(SliceSpec::parse("oblique:100,100,100:1,1,1").cut(image), Error);
  EXPECT_THROW(SliceSpec::parse("oblique:0,0,0:0,0,0"), Error);
  EXPECT_THROW(SliceSpec::parse("oblique:0,0:1,0,0"), Error);
  EXPECT_THROW(SliceSpec::parse("oblique:0,0,0"), Error);
  EXPECT_EQ(SliceSpec::parse("y:-0.125").toString(), "y:-0.125");
}

TEST(TransferFunction, EditedFunctionAndAbsolutePoints)
{
  // The MR preset is relative: on the range 0..200 its points are at 0, 20, 80, 200.
  const TransferFunctionPreset mr = TransferFunctionPreset::preset("mr").absolute({ 0, 200 });
  EXPECT_FALSE(mr.Relative);
  ASSERT_EQ(mr.Opacities.size(), 4u);
  EXPECT_DOUBLE_EQ(mr.Opacities[1][0], 20.0);
  EXPECT_DOUBLE_EQ(mr.Opacities[2][0], 80.0);
  EXPECT_DOUBLE_EQ(mr.Opacities[3][0], 200.0);
  // Absolute presets do not move.
  const auto& bone = TransferFunctionPreset::preset("ct-bone");
  EXPECT_EQ(bone.absolute({ 0, 1 }).Opacities, bone.Opacities);
  // An edited function is what the volume gets, interpolated linearly between its points.
  TransferFunctionPreset edited = mr;
  edited.Opacities.push_back({ 100, 0.5 });
  edited = edited.absolute({ 0, 1 }); // sorts
  EXPECT_DOUBLE_EQ(edited.Opacities[3][0], 100.0);
  auto property = edited.makeProperty({ 0, 200 });
  EXPECT_NEAR(property->GetScalarOpacity()->GetValue(90), 0.5 * (0.25 + 0.5), 1e-9);
  EXPECT_NEAR(property->GetScalarOpacity()->GetValue(150), 0.5 * (0.5 + 0.8), 1e-9);
  edited.Opacities.clear();
  EXPECT_THROW(edited.validate("tf"), Error);
}

// Axis-aligned slices of images take a direct path (the two voxel layers around the plane);
// its values equal vtkCutter's, which interpolates along the same voxel edges.
TEST(ObliqueSlice, AxisSliceOfAnImageEqualsVtkCutter)
{
  auto image = linearImage();
  vtkNew<vtkDoubleArray> h;
  h->SetName("h");
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    double p[3];
    image->GetPoint(i, p);
    h->InsertNextValue(p[0] * p[1] * p[2] + p[2] * p[2]); // not linear
  }
  image->GetPointData()->AddArray(h);
  for (const char* text : { "z:3.3", "x:2.25", "y:4", "z:8" })
  {
    const SliceSpec s = SliceSpec::parse(text);
    vtkSmartPointer<vtkPolyData> fast = s.cut(image);
    // The same plane, oblique, goes through vtkCutter.
    SliceSpec o;
    o.Oblique = true;
    double origin[3], normal[3];
    s.plane(origin, normal);
    o.Origin = { origin[0], origin[1], origin[2] };
    o.Normal = { normal[0], normal[1], normal[2] };
    vtkSmartPointer<vtkPolyData> cut = o.cut(image);
    ASSERT_EQ(fast->GetNumberOfPoints(), cut->GetNumberOfPoints()) << text;
    vtkDataArray* fh = fast->GetPointData()->GetArray("h");
    vtkDataArray* ch = cut->GetPointData()->GetArray("h");
    ASSERT_NE(fh, nullptr);
    ASSERT_NE(ch, nullptr);
    ASSERT_NE(fast->GetPointData()->GetScalars(), nullptr);
    for (vtkIdType i = 0; i < cut->GetNumberOfPoints(); ++i)
    {
      double p[3];
      cut->GetPoint(i, p);
      const vtkIdType j = fast->FindPoint(p);
      double q[3];
      fast->GetPoint(j, q);
      EXPECT_NEAR(std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]), 0.0, 1e-5) << text;
      EXPECT_NEAR(fh->GetTuple1(j), ch->GetTuple1(i), 1e-4 * (1 + std::abs(ch->GetTuple1(i))))
        << text;
    }
  }
}
