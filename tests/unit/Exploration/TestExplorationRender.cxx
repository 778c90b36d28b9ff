// SPDX-License-Identifier: GPL-3.0-or-later
// `parallax render --color-by/--colormap/--volume/--slice` through the headless renderer and
// the CLI's render extension, compared with baselines in tests/baselines (exploration_*.png).
#include "pxCliCommand.h"
#include "pxError.h"
#include "pxExplorationCli.h"
#include "pxExplorationSection.h"
#include "pxExplorationView.h"
#include "pxGeometryCache.h"
#include "pxHeadlessRenderer.h"
#include "pxImageComparison.h"
#include "pxScene.h"
#include "pxSceneFile.h"
#include "pxSceneRenderer.h"

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkImageData.h>
#include <vtkImageSlice.h>
#include <vtkLookupTable.h>
#include <vtkMapper.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVolume.h>
#include <vtkVolumeCollection.h>
#include <vtkXMLPolyDataReader.h>

#include <gtest/gtest.h>

#include <algorithm>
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

namespace
{
bool samePixels(vtkImageData* a, vtkImageData* b)
{
  auto* pa = vtkUnsignedCharArray::SafeDownCast(a->GetPointData()->GetScalars());
  auto* pb = vtkUnsignedCharArray::SafeDownCast(b->GetPointData()->GetScalars());
  if (!pa || !pb || pa->GetNumberOfValues() != pb->GetNumberOfValues())
  {
    return false;
  }
  for (vtkIdType i = 0; i < pa->GetNumberOfValues(); ++i)
  {
    if (pa->GetValue(i) != pb->GetValue(i))
    {
      return false;
    }
  }
  return true;
}

Scene withSection(const std::string& file, const ExplorationSection& section)
{
  Scene scene = Scene::fromDataFile(file);
  scene.at(scene.roots().front()).Sections[ExplorationSection::Key] = section.toJson();
  return scene;
}
} // namespace

// A scene file's per-node section is drawn exactly as the same render options draw it.
TEST_F(ExplorationRender, SceneSectionColoursLikeTheOptions)
{
  ExplorationSection section;
  section.ColorBy = "Classification";
  section.ColorMap = "categorical";
  const Scene scene = withSection(Data + "simple.las", section);
  RenderOptions o = options();
  o.Preset = CameraPreset::Front;
  HeadlessRenderer renderer;
  vtkSmartPointer<vtkImageData> fromSection = renderer.render(scene, o);
  // Through the scene file, as `parallax render scene.parallax.json` reads it.
  const std::string dir = PARALLAX_TEST_OUTPUT_DIR "/exploration-section";
  std::filesystem::create_directories(dir);
  SceneFile::save(scene, dir + "/las.parallax.json");
  vtkSmartPointer<vtkImageData> fromFile =
    renderer.render(SceneFile::load(dir + "/las.parallax.json"), o);
  RenderOptions direct = o;
  direct.ColorBy = "Classification";
  direct.ColorMap = "categorical";
  vtkSmartPointer<vtkImageData> fromOptions =
    renderer.render(Scene::fromDataFile(Data + "simple.las"), direct);
  vtkSmartPointer<vtkImageData> plain =
    renderer.render(Scene::fromDataFile(Data + "simple.las"), o);
  EXPECT_TRUE(samePixels(fromSection, fromOptions));
  EXPECT_TRUE(samePixels(fromFile, fromOptions));
  EXPECT_FALSE(samePixels(fromSection, plain));
}

TEST_F(ExplorationRender, SceneSectionVolumeAndSlices)
{
  ExplorationSection section;
  section.Slices = {
    SliceSpec::parse("x:96"), SliceSpec::parse("y:120"), SliceSpec::parse("z:80")
  };
  section.ColorMap = "inferno";
  RenderOptions o = options();
  HeadlessRenderer renderer;
  vtkSmartPointer<vtkImageData> fromSection =
    renderer.render(withSection(Data + "HeadMRVolume.mhd", section), o);
  RenderOptions direct = o;
  direct.Slices = { "x:96", "y:120", "z:80" };
  direct.ColorMap = "inferno";
  EXPECT_TRUE(samePixels(
    fromSection, renderer.render(Scene::fromDataFile(Data + "HeadMRVolume.mhd"), direct)));

  // Window/level narrows the grey range: a different image from the full range.
  ExplorationSection grey;
  grey.Slices = { SliceSpec::parse("z:80") };
  vtkSmartPointer<vtkImageData> full =
    renderer.render(withSection(Data + "HeadMRVolume.mhd", grey), o);
  grey.WindowLevel = std::array<double, 2>{ 40, 40 };
  vtkSmartPointer<vtkImageData> windowed =
    renderer.render(withSection(Data + "HeadMRVolume.mhd", grey), o);
  EXPECT_FALSE(samePixels(full, windowed));
  grey.WindowLevel.reset();
  grey.Slices = { SliceSpec::parse("oblique:94,122,82:1,0,1") };
  vtkSmartPointer<vtkImageData> oblique =
    renderer.render(withSection(Data + "HeadMRVolume.mhd", grey), o);
  EXPECT_FALSE(samePixels(full, oblique));

  // An edited transfer function renders as the preset does when it has the preset's points.
  ExplorationSection volume;
  volume.Volume = true;
  volume.VolumePreset = "mr";
  vtkSmartPointer<vtkImageData> preset =
    renderer.render(withSection(Data + "HeadMRVolume.mhd", volume), o);
  volume.Transfer = TransferFunctionPreset::preset("mr").absolute({ 0, 255 });
  EXPECT_TRUE(
    samePixels(preset, renderer.render(withSection(Data + "HeadMRVolume.mhd", volume), o)));
  EXPECT_GT(distinctColours(preset), 500u);
}

TEST_F(ExplorationRender, BadSectionIsTheObjectsError)
{
  ExplorationSection section;
  section.ColorBy = "NoSuchArray";
  HeadlessRenderer renderer;
  try
  {
    renderer.render(withSection(Data + "simple.las", section), options());
    ADD_FAILURE() << "no error";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("NoSuchArray"), std::string::npos) << e.what();
  }
  section = ExplorationSection();
  section.Volume = true;
  EXPECT_THROW(renderer.render(withSection(Data + "simple.las", section), options()), Error);
}

// Removing a section returns the actor to its plain surface and material (what undo does).
TEST_F(ExplorationRender, RemovedSectionRestoresTheSurface)
{
  vtkNew<vtkRenderer> renderer;
  GeometryCache cache;
  SceneRenderer staged(renderer, cache);
  ExplorationSection section;
  section.Volume = true;
  section.Slices = { SliceSpec::parse("z:80") };
  Scene scene = withSection(Data + "HeadMRVolume.mhd", section);
  const NodeId id = scene.roots().front();
  staged.build(scene);
  vtkActor* actor = staged.actor(id);
  ASSERT_NE(actor, nullptr);
  const std::vector<vtkProp*> props = staged.decorations(id);
  ASSERT_EQ(props.size(), 3u); // volume, slice, scalar bar
  EXPECT_NE(vtkVolume::SafeDownCast(props[0]), nullptr);
  EXPECT_EQ(staged.nodeOf(props[1]), id);
  EXPECT_EQ(renderer->GetVolumes()->GetNumberOfItems(), 1);
  const vtkIdType outlinePoints = actor->GetMapper()->GetInput()->GetNumberOfPoints();
  EXPECT_EQ(outlinePoints, 8);

  // A slice edit keeps the volume (and its GPU resources); a transfer-function edit does not.
  section.Slices = { SliceSpec::parse("z:40") };
  scene.at(id).Sections[ExplorationSection::Key] = section.toJson();
  staged.updateNode(scene, id);
  std::vector<vtkProp*> after = staged.decorations(id);
  ASSERT_EQ(after.size(), 3u);
  EXPECT_EQ(after[0], props[0]);
  EXPECT_NE(after[1], props[1]);
  EXPECT_EQ(renderer->GetVolumes()->GetNumberOfItems(), 1);
  EXPECT_EQ(renderer->GetActors()->GetNumberOfItems(), 1);   // the outline
  EXPECT_NE(vtkImageSlice::SafeDownCast(after[1]), nullptr); // the slice: vtkImageResliceMapper
  EXPECT_TRUE(renderer->HasViewProp(after[1]));
  section.VolumePreset = "ct-bone";
  scene.at(id).Sections[ExplorationSection::Key] = section.toJson();
  staged.updateNode(scene, id);
  after = staged.decorations(id);
  ASSERT_EQ(after.size(), 3u);
  EXPECT_NE(after[0], props[0]);
  EXPECT_EQ(renderer->GetVolumes()->GetNumberOfItems(), 1);

  scene.at(id).Sections.clear();
  staged.updateNode(scene, id);
  EXPECT_TRUE(staged.decorations(id).empty());
  EXPECT_EQ(renderer->GetVolumes()->GetNumberOfItems(), 0);
  EXPECT_EQ(renderer->GetActors()->GetNumberOfItems(), 1);
  const vtkIdType surfacePoints = cache.object(scene.at(id).Object, scene)->GetNumberOfPoints();
  EXPECT_EQ(staged.actor(id)->GetMapper()->GetInput()->GetNumberOfPoints(), surfacePoints);
  EXPECT_GT(surfacePoints, 8);
  EXPECT_TRUE(staged.actor(id)->GetProperty()->GetLighting());
}

// "Range over time": the scene section and `render --range-over-time` colour a time-varying
// file (.pvd) with the range of all its steps, computed here independently file by file.
TEST_F(ExplorationRender, RangeOverTimeColoursWithTheRangeOfAllSteps)
{
  const std::string series = PARALLAX_TEST_DATA_DIR "/Exploration/timeseries/";
  std::array<double, 2> all{ 1e300, -1e300 };
  for (const char* file : { "wave_000.vtp", "wave_001.vtp", "wave_002.vtp" })
  {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName((series + file).c_str());
    reader->Update();
    const double* r = reader->GetOutput()->GetPointData()->GetArray("height")->GetRange();
    all[0] = std::min(all[0], r[0]);
    all[1] = std::max(all[1], r[1]);
  }
  RenderOptions o = options();
  o.Preset = CameraPreset::Front;
  HeadlessRenderer renderer;
  ExplorationSection section;
  section.ColorBy = "height";
  section.RangeOverTime = true;
  vtkSmartPointer<vtkImageData> fromSection =
    renderer.render(withSection(series + "wave.pvd", section), o);
  RenderOptions custom = o;
  custom.ColorBy = "height";
  custom.ColorRange = all;
  vtkSmartPointer<vtkImageData> fromRange =
    renderer.render(Scene::fromDataFile(series + "wave.pvd"), custom);
  RenderOptions first = o;
  first.ColorBy = "height";
  vtkSmartPointer<vtkImageData> firstStep =
    renderer.render(Scene::fromDataFile(series + "wave.pvd"), first);
  EXPECT_TRUE(samePixels(fromSection, fromRange));
  EXPECT_FALSE(samePixels(fromSection, firstStep)); // the first step's own range is narrower
  renderRangeOverTime() = true;
  vtkSmartPointer<vtkImageData> fromFlag =
    renderer.render(Scene::fromDataFile(series + "wave.pvd"), first);
  EXPECT_THROW(renderer.render(Scene::fromDataFile(series + "wave.pvd"), custom), Error);
  renderRangeOverTime() = false;
  EXPECT_TRUE(samePixels(fromFlag, fromRange));
}

namespace
{
/** The colours (r, g, b) a few pixels inside the left and right ends of the object on the middle
 * row. */
std::array<std::array<int, 3>, 2> rowEnds(vtkImageData* image, int inset)
{
  auto* px = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  int dims[3];
  image->GetDimensions(dims);
  const int y = dims[1] / 2;
  auto at = [&](int x)
  {
    const vtkIdType i = static_cast<vtkIdType>(y) * dims[0] + x;
    return std::array<int, 3>{
      px->GetValue(3 * i), px->GetValue(3 * i + 1), px->GetValue(3 * i + 2)
    };
  };
  const std::array<int, 3> background = at(0);
  int first = -1, last = -1;
  for (int x = 0; x < dims[0]; ++x)
  {
    if (at(x) != background)
    {
      first = first < 0 ? x : first;
      last = x;
    }
  }
  if (first < 0 || last - first < 4 * inset)
  {
    ADD_FAILURE() << "the object is not on the middle row";
    return { background, background };
  }
  return { at(first + inset), at(last - inset) };
}

// Tolerance: at least 170 in the one channel (the headlight's diffuse shading darkens pure
// red to about 205) and at most 30 in the others (the few pixels of inset blend towards the
// other end's colour, and specular light adds a little grey).
void expectPure(const std::array<int, 3>& rgb, int channel, const char* what)
{
  for (int c = 0; c < 3; ++c)
  {
    if (c == channel)
    {
      EXPECT_GE(rgb[c], 170) << what << ": " << rgb[0] << "," << rgb[1] << "," << rgb[2];
    }
    else
    {
      EXPECT_LE(rgb[c], 30) << what << ": " << rgb[0] << "," << rgb[1] << "," << rgb[2];
    }
  }
}
} // namespace

// A custom colour map (the section's transfer_function on a surface coloured by an array):
// ramp.vtp's point array "ramp" is 0 at the left edge and 4 at the right; the map is 0 -> red,
// 4 -> blue, so the left end renders red and the right end blue (the preset would not).
TEST_F(ExplorationRender, CustomColourMapColoursTheSurface)
{
  ExplorationSection section;
  section.ColorBy = "point:ramp";
  section.ScalarBar = false;
  TransferFunctionPreset transfer;
  transfer.Colors = { { 0, 1, 0, 0 }, { 4, 0, 0, 1 } };
  transfer.Opacities = { { 0, 1 }, { 4, 1 } };
  section.Transfer = transfer;
  const ExplorationSection back = ExplorationSection::fromJson(section.toJson(), "test");
  EXPECT_EQ(back, section);
  ASSERT_TRUE(back.Transfer);
  ASSERT_EQ(back.Transfer->Colors.size(), 2u);
  EXPECT_EQ(back.Transfer->Colors[1], (std::array<double, 4>{ 4, 0, 0, 1 }));
  ASSERT_EQ(back.Transfer->Opacities.size(), 2u);
  EXPECT_EQ(back.Transfer->Opacities[0], (std::array<double, 2>{ 0, 1 }));

  RenderOptions o = options();
  o.Preset = CameraPreset::Front;
  HeadlessRenderer renderer;
  vtkSmartPointer<vtkImageData> custom = renderer.render(withSection(Data + "ramp.vtp", back), o);
  const auto ends = rowEnds(custom, 3);
  expectPure(ends[0], 0, "left (ramp 0)");
  expectPure(ends[1], 2, "right (ramp 4)");

  // The same from the scene file `parallax render` reads (cli.exploration.render_custom_colormap).
  vtkSmartPointer<vtkImageData> fromFile =
    renderer.render(SceneFile::load(Data + "custom_colormap.parallax.json"), o);
  EXPECT_TRUE(samePixels(custom, fromFile));

  // Without the transfer function the preset (viridis) colours it: not red at the left.
  section.Transfer.reset();
  vtkSmartPointer<vtkImageData> preset =
    renderer.render(withSection(Data + "ramp.vtp", section), o);
  EXPECT_FALSE(samePixels(custom, preset));
  EXPECT_LT(rowEnds(preset, 3)[0][0], 150);
}

// The custom colour map's table: the opacity points are the per-value alpha, the colour points
// the colours (linear in between), and the scalar bar shows the same table.
TEST_F(ExplorationRender, CustomColourMapTableHasTheOpacities)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((Data + "ramp.vtp").c_str());
  reader->Update();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(reader->GetOutput());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkRenderer> renderer;
  ExplorationView view;
  view.ColorBy = "ramp";
  TransferFunctionPreset transfer;
  transfer.Colors = { { 0, 1, 0, 0 }, { 4, 0, 0, 1 } };
  transfer.Opacities = { { 0, 0.2 }, { 4, 1 } };
  view.Transfer = transfer;
  const ExplorationView::Outcome outcome = view.apply(renderer, actor, nullptr, true);
  EXPECT_TRUE(outcome.Colored);
  auto* table = vtkLookupTable::SafeDownCast(mapper->GetLookupTable());
  ASSERT_NE(table, nullptr);
  EXPECT_EQ(table->GetNumberOfTableValues(), 256);
  EXPECT_NEAR(table->GetOpacity(0.0), 0.2, 0.01);
  EXPECT_NEAR(table->GetOpacity(2.0), 0.6, 0.01);
  EXPECT_NEAR(table->GetOpacity(4.0), 1.0, 0.01);
  double rgb[3];
  table->GetColor(2.0, rgb);
  EXPECT_NEAR(rgb[0], 0.5, 0.01);
  EXPECT_NEAR(rgb[2], 0.5, 0.01);
  table->GetColor(4.0, rgb);
  EXPECT_NEAR(rgb[2], 1.0, 1e-9);
  vtkScalarBarActor* bar = nullptr;
  for (vtkProp* p : outcome.Props)
  {
    bar = bar ? bar : vtkScalarBarActor::SafeDownCast(p);
  }
  ASSERT_NE(bar, nullptr);
  EXPECT_EQ(bar->GetLookupTable(), table);
}
