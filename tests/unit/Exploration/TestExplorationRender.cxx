// SPDX-License-Identifier: GPL-3.0-or-later
// `parallax render --color-by/--colormap/--volume/--slice` through the headless renderer and
// the CLI's render extension, compared with baselines in tests/baselines (exploration_*.png).
#include "pxCliCommand.h"
#include "pxError.h"
#include "pxHeadlessRenderer.h"
#include "pxImageComparison.h"
#include "pxScene.h"

#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

using namespace parallax;

namespace
{
const std::string Data = PARALLAX_TEST_DATA_DIR "/Exploration/";

class ExplorationRender : public ::testing::Test
{
protected:
  static void SetUpTestSuite() { runCliStartup(); }

  static RenderOptions options()
  {
    RenderOptions o;
    o.Width = 320;
    o.Height = 240;
    return o;
  }

  void expectBaseline(const Scene& scene, const RenderOptions& o, const std::string& name)
  {
    HeadlessRenderer renderer;
    vtkSmartPointer<vtkImageData> image = renderer.render(scene, o);
    const ImageComparison c = ImageComparison::compare(image, name);
    EXPECT_TRUE(c.Passed) << c.Message;
  }
};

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

TEST_F(ExplorationRender, ExtensionIsInstalled)
{
  EXPECT_TRUE(hasRenderExtension());
}

TEST_F(ExplorationRender, ColorByCategoricalClassification)
{
  const Scene scene = Scene::fromDataFile(Data + "simple.las");
  RenderOptions o = options();
  o.ColorBy = "Classification";
  o.ColorMap = "categorical";
  o.Preset = CameraPreset::Front;
  expectBaseline(scene, o, "exploration_las_classification");
}

TEST_F(ExplorationRender, ColorByIntensityLogViridis)
{
  const Scene scene = Scene::fromDataFile(Data + "simple.las");
  RenderOptions o = options();
  o.ColorBy = "point:Intensity";
  o.ColorRange = std::array<double, 2>{ 1.0, 255.0 };
  o.LogScale = true;
  o.Preset = CameraPreset::Front;
  expectBaseline(scene, o, "exploration_las_intensity_log");
}

TEST_F(ExplorationRender, VolumeMr)
{
  const Scene scene = Scene::fromDataFile(Data + "HeadMRVolume.mhd");
  RenderOptions o = options();
  o.Volume = true;
  o.VolumePreset = "mr";
  HeadlessRenderer renderer;
  vtkSmartPointer<vtkImageData> image = renderer.render(scene, o);
  // A volume rendering shades many levels, an outline alone a handful.
  EXPECT_GT(distinctColours(image), 500u);
  const ImageComparison c = ImageComparison::compare(image, "exploration_volume_mr");
  EXPECT_TRUE(c.Passed) << c.Message;
}

TEST_F(ExplorationRender, OrthogonalSlices)
{
  const Scene scene = Scene::fromDataFile(Data + "HeadMRVolume.mhd");
  RenderOptions o = options();
  o.Slices = { "x:96", "y:120", "z:80" };
  o.ColorMap = "inferno";
  expectBaseline(scene, o, "exploration_slices_inferno");
}

TEST_F(ExplorationRender, BadOptionsFailClearly)
{
  const Scene scene = Scene::fromDataFile(Data + "HeadMRVolume.mhd");
  HeadlessRenderer renderer;
  RenderOptions o = options();
  o.ColorBy = "NoSuchArray";
  EXPECT_THROW(renderer.render(scene, o), Error);
  o = options();
  o.Slices = { "z:5000" };
  EXPECT_THROW(renderer.render(scene, o), Error);
  o = options();
  o.Volume = true;
  o.ColorMap = "nonsense";
  EXPECT_THROW(renderer.render(scene, o), Error);
  const Scene cloud = Scene::fromDataFile(Data + "simple.las");
  o = options();
  o.Volume = true;
  EXPECT_THROW(renderer.render(cloud, o), Error); // a point cloud is no volume
}
