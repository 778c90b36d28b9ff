// SPDX-License-Identifier: GPL-3.0-or-later
// Probes (values at grid points, linear interpolation between), colour maps against their
// published values, colour mapping of a mapper, transfer-function presets and slices.
#include "pxArrayStatistics.h"
#include "pxColorMap.h"
#include "pxColorMapping.h"
#include "pxError.h"
#include "pxExplorationReaders.h"
#include "pxImageSlice.h"
#include "pxProbe.h"
#include "pxReaderRegistry.h"
#include "pxVolumePresets.h"

#include <vtkCellData.h>
#include <vtkColorTransferFunction.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkLookupTable.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkShortArray.h>
#include <vtkVolumeProperty.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

using namespace parallax;

namespace
{
/** f(x, y, z) = 2x + 3y - z + 1 on a 5 x 4 x 3 grid, spacing (0.5, 1, 2), origin (1, -1, 0). */
double f(double x, double y, double z)
{
  return 2 * x + 3 * y - z + 1;
}

vtkSmartPointer<vtkImageData> linearImage()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(5, 4, 3);
  image->SetSpacing(0.5, 1, 2);
  image->SetOrigin(1, -1, 0);
  vtkNew<vtkDoubleArray> values;
  values->SetName("f");
  vtkNew<vtkFloatArray> vectors;
  vectors->SetName("v");
  vectors->SetNumberOfComponents(3);
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    double p[3];
    image->GetPoint(i, p);
    values->InsertNextValue(f(p[0], p[1], p[2]));
    vectors->InsertNextTuple3(3, 4, p[2]); // magnitude sqrt(25 + z^2)
  }
  image->GetPointData()->SetScalars(values);
  image->GetPointData()->AddArray(vectors);
  return image;
}
} // namespace

TEST(Probe, ValuesAtGridPointsAreTheData)
{
  auto image = linearImage();
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); i += 7)
  {
    double p[3];
    image->GetPoint(i, p);
    const ProbeResult r = ProbeResult::atPoint(image, { p[0], p[1], p[2] });
    ASSERT_TRUE(r.Samples[0].Valid);
    EXPECT_DOUBLE_EQ(r.value(0, "f"), image->GetPointData()->GetScalars()->GetTuple1(i));
  }
}

TEST(Probe, LinearInterpolationBetweenPoints)
{
  auto image = linearImage();
  // Trilinear interpolation reproduces a linear function exactly, anywhere inside.
  const ProbeResult r = ProbeResult::atPoints(image, { { 1.3, 0.25, 1.1 }, { 2.9, 1.9, 3.7 } });
  EXPECT_NEAR(r.value(0, "f"), f(1.3, 0.25, 1.1), 1e-12);
  EXPECT_NEAR(r.value(1, "f"), f(2.9, 1.9, 3.7), 1e-12);
  // Along a line: samples evenly spaced, both ends included, distances from the start.
  const ProbeResult line = ProbeResult::alongLine(image, { 1, -1, 0 }, { 3, 2, 4 }, 5);
  ASSERT_EQ(line.Samples.size(), 5u);
  EXPECT_NEAR(line.Samples[4].Distance, std::sqrt(4.0 + 9.0 + 16.0), 1e-12);
  for (std::size_t i = 0; i < 5; ++i)
  {
    const auto& p = line.Samples[i].Position;
    EXPECT_TRUE(line.Samples[i].Valid);
    EXPECT_NEAR(line.value(i, "f"), f(p[0], p[1], p[2]), 1e-12);
  }
  // Outside the grid: invalid.
  EXPECT_FALSE(ProbeResult::atPoint(image, { -5, 0, 0 }).Samples[0].Valid);
  EXPECT_THROW(ProbeResult::alongLine(image, { 0, 0, 0 }, { 1, 1, 1 }, 1), Error);
}

TEST(Probe, IntegerVolumesInterpolateWithoutRounding)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(2, 1, 1);
  vtkNew<vtkShortArray> s;
  s->SetName("s");
  s->InsertNextValue(605);
  s->InsertNextValue(1022);
  image->GetPointData()->SetScalars(s);
  // (605 + 1022) / 2 = 813.5 exactly; a short array would round it.
  EXPECT_DOUBLE_EQ(ProbeResult::atPoint(image, { 0.5, 0, 0 }).value(0, "s"), 813.5);
  EXPECT_DOUBLE_EQ(ProbeResult::atPoint(image, { 0.25, 0, 0 }).value(0, "s"), 709.25);
}

TEST(Probe, HeadsqGridPointAndMidpoint)
{
  const std::string path = PARALLAX_SHARED_DATA_DIR "/datasets/volumes/headsq/quarter.nhdr";
  if (!std::filesystem::exists(path))
  {
    GTEST_SKIP() << "shared data file missing: " << path;
  }
  ReaderRegistry registry;
  registerExplorationReaders(registry);
  vtkSmartPointer<vtkDataObject> data = registry.read(path);
  auto* image = vtkImageData::SafeDownCast(data);
  ASSERT_NE(image, nullptr);
  // Voxel (10, 20, 30) is at (32, 64, 45) with spacing 3.2 x 3.2 x 1.5.
  const double a = image->GetScalarComponentAsDouble(10, 20, 30, 0);
  const double b = image->GetScalarComponentAsDouble(11, 20, 30, 0);
  EXPECT_EQ(ProbeResult::atPoint(image, { 32, 64, 45 }).value(0, "ImageFile"), a);
  EXPECT_DOUBLE_EQ(
    ProbeResult::atPoint(image, { 33.6, 64, 45 }).value(0, "ImageFile"), (a + b) / 2);
}

TEST(Probe, CsvAndJson)
{
  auto image = linearImage();
  const ProbeResult line = ProbeResult::alongLine(image, { 1, -1, 0 }, { 3, 2, 4 }, 3);
  const std::string csv = line.toCsv();
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "distance,x,y,z,valid,f,v_0,v_1,v_2");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
  EXPECT_NE(line.toJson().find("\"valid\": true"), std::string::npos);
}

TEST(ColorMap, PublishedValues)
{
  // matplotlib's viridis: #440154 at 0, #21918c at 0.5, #fde725 at 1.
  const ColorMap& viridis = ColorMap::preset("viridis");
  ASSERT_EQ(viridis.Colors.size(), 256u);
  EXPECT_NEAR(viridis.at(0)[0] * 255, 0x44, 0.5);
  EXPECT_NEAR(viridis.at(0)[1] * 255, 0x01, 0.5);
  EXPECT_NEAR(viridis.at(0)[2] * 255, 0x54, 0.5);
  EXPECT_NEAR(viridis.at(1)[0] * 255, 0xfd, 0.5);
  EXPECT_NEAR(viridis.at(1)[1] * 255, 0xe7, 0.5);
  EXPECT_NEAR(viridis.at(1)[2] * 255, 0x25, 0.5);
  EXPECT_NEAR(viridis.at(0.5)[1] * 255, 0x91, 1.0);
  // Moreland's cool-warm: its table gives (221, 221, 221) at the midpoint, the end points
  // (59, 76, 192) and (180, 4, 38).
  const ColorMap& coolWarm = ColorMap::preset("cool-warm");
  EXPECT_NEAR(coolWarm.at(0.5)[0] * 255, 221, 1.5);
  EXPECT_NEAR(coolWarm.at(0.5)[1] * 255, 221, 1.5);
  EXPECT_NEAR(coolWarm.at(0)[2] * 255, 192, 1.0);
  EXPECT_NEAR(coolWarm.at(1)[0] * 255, 180, 1.0);
  // blue-red: HSV hue 240 -> 0 degrees, so pure green half-way.
  const auto mid = ColorMap::preset("blue-red").at(0.5);
  EXPECT_NEAR(mid[0], 0, 0.01);
  EXPECT_NEAR(mid[1], 1, 0.01);
  EXPECT_NEAR(mid[2], 0, 0.01);
  for (const char* name : { "plasma", "inferno", "magma", "cividis" })
  {
    EXPECT_EQ(ColorMap::preset(name).Colors.size(), 256u) << name;
  }
  EXPECT_EQ(ColorMap::preset("categorical").Colors.size(), 10u);
  EXPECT_THROW(ColorMap::preset("jet"), Error);
}

TEST(ColorMap, LogScaleLookupTable)
{
  const ColorMap& viridis = ColorMap::preset("viridis");
  auto lut = viridis.makeLookupTable(1, 100, true);
  double rgb[3];
  lut->GetColor(10.0, rgb); // log10: half-way between 1 and 100
  const auto expected = viridis.at(0.5);
  EXPECT_NEAR(rgb[0], expected[0], 0.01);
  EXPECT_NEAR(rgb[1], expected[1], 0.01);
  EXPECT_THROW(viridis.makeLookupTable(0, 100, true), Error);
}

TEST(ColorMapping, ParseAndRanges)
{
  const ColorBy c = ColorBy::parse("cell:Velocity:magnitude");
  EXPECT_EQ(c.Where, ColorBy::Association::Cell);
  EXPECT_EQ(c.Array, "Velocity");
  EXPECT_EQ(c.Component, -1);
  EXPECT_EQ(ColorBy::parse("Normals:z").Component, 2);
  EXPECT_EQ(ColorBy::parse("v:1").Component, 1);
  EXPECT_THROW(ColorBy::parse("v:w"), Error);
  auto image = linearImage();
  vtkDataArray* v = image->GetPointData()->GetArray("v");
  // |(3, 4, z)| for z in {0, 2, 4}: 5 .. sqrt(41).
  const auto mag = ColorMapping::dataRange(v, -1, false);
  EXPECT_DOUBLE_EQ(mag[0], 5.0);
  EXPECT_DOUBLE_EQ(mag[1], std::sqrt(41.0));
  const auto z = ColorMapping::dataRange(v, 2, true); // positive only: 2 .. 4
  EXPECT_DOUBLE_EQ(z[0], 2.0);
  EXPECT_DOUBLE_EQ(z[1], 4.0);
}

TEST(ColorMapping, AppliedToAMapper)
{
  auto image = linearImage();
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(vtkNew<vtkPoints>());
  poly->GetPoints()->SetNumberOfPoints(image->GetNumberOfPoints());
  poly->GetPointData()->ShallowCopy(image->GetPointData());
  vtkNew<vtkDoubleArray> cells;
  cells->SetName("c");
  poly->GetCellData()->AddArray(cells);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  ColorBy spec = ColorBy::parse("v:magnitude");
  spec.Map = "plasma";
  const ColorMapping m = ColorMapping::apply(mapper, poly, spec);
  EXPECT_TRUE(mapper->GetScalarVisibility());
  EXPECT_EQ(mapper->GetScalarMode(), VTK_SCALAR_MODE_USE_POINT_FIELD_DATA);
  EXPECT_STREQ(mapper->GetArrayName(), "v");
  EXPECT_EQ(mapper->GetLookupTable(), m.Table.Get());
  EXPECT_EQ(m.Table->GetVectorMode(), vtkScalarsToColors::MAGNITUDE);
  EXPECT_DOUBLE_EQ(m.Table->GetRange()[0], 5.0);
  EXPECT_EQ(m.title(), "v[magnitude]");
  // The colour of the lowest value is plasma's first colour (the table holds 8-bit colours).
  double rgb[3];
  m.Table->GetColor(5.0, rgb);
  EXPECT_NEAR(rgb[0], ColorMap::preset("plasma").at(0)[0], 0.5 / 255);
  // Custom range.
  spec.Range = std::array<double, 2>{ 0.0, 10.0 };
  EXPECT_DOUBLE_EQ(ColorMapping::apply(mapper, poly, spec).Table->GetRange()[1], 10.0);
  // Cell data: "c" is only a cell array.
  ColorBy cell = ColorBy::parse("c");
  EXPECT_THROW(ColorMapping::apply(mapper, poly, cell), Error); // no values: no finite range
  EXPECT_THROW(ColorMapping::apply(mapper, poly, ColorBy::parse("nothing")), Error);
  EXPECT_THROW(ColorMapping::apply(mapper, poly, ColorBy::parse("v:5")), Error);
}

TEST(ColorMapping, CategoricalOneColourPerValue)
{
  vtkNew<vtkPolyData> poly;
  vtkNew<vtkDoubleArray> labels;
  labels->SetName("class");
  for (double v : { 2.0, 7.0, 2.0, 9.0 })
  {
    labels->InsertNextValue(v);
  }
  poly->GetPointData()->AddArray(labels);
  vtkNew<vtkPolyDataMapper> mapper;
  ColorBy spec = ColorBy::parse("class");
  spec.Map = "categorical";
  const ColorMapping m = ColorMapping::apply(mapper, poly, spec);
  EXPECT_TRUE(m.Table->GetIndexedLookup());
  EXPECT_EQ(m.Table->GetNumberOfAnnotatedValues(), 3);
  double a[3], b[3];
  m.Table->GetColor(2.0, a);
  m.Table->GetColor(7.0, b);
  EXPECT_NE(a[0] + 10 * a[1] + 100 * a[2], b[0] + 10 * b[1] + 100 * b[2]);
}

TEST(VolumePresets, TransferFunctions)
{
  const auto names = TransferFunctionPreset::names();
  EXPECT_EQ(names.size(), 3u);
  const auto& bone = TransferFunctionPreset::preset("ct-bone");
  auto property = bone.makeProperty({ -1024, 3071 });
  // Air and fat are invisible, bone (1000 HU) is opaque.
  EXPECT_DOUBLE_EQ(property->GetScalarOpacity()->GetValue(-500), 0.0);
  EXPECT_GT(property->GetScalarOpacity()->GetValue(1000), 0.7);
  // MR is relative: invisible below 10 % of the range, ramping above.
  auto mr = TransferFunctionPreset::preset("mr").makeProperty({ 0, 1000 });
  EXPECT_DOUBLE_EQ(mr->GetScalarOpacity()->GetValue(50), 0.0);
  EXPECT_NEAR(mr->GetScalarOpacity()->GetValue(400), 0.25, 1e-9);
  EXPECT_EQ(TransferFunctionPreset::guess({ -1024, 2000 }).Name, "ct-bone");
  EXPECT_EQ(TransferFunctionPreset::guess({ 0, 3926 }).Name, "mr");
  EXPECT_THROW(TransferFunctionPreset::preset("pet"), Error);
  vtkNew<vtkImageData> empty;
  EXPECT_THROW(TransferFunctionPreset::makeVolume(empty, "mr"), Error);
}

TEST(Slice, CutInterpolatesLinearly)
{
  auto image = linearImage();
  const SliceSpec s = SliceSpec::parse("z:1.5");
  EXPECT_EQ(s.Axis, 2);
  vtkSmartPointer<vtkPolyData> cut = s.cut(image);
  ASSERT_GT(cut->GetNumberOfPoints(), 0);
  vtkDataArray* values = cut->GetPointData()->GetArray("f");
  ASSERT_NE(values, nullptr);
  for (vtkIdType i = 0; i < cut->GetNumberOfPoints(); ++i)
  {
    double p[3];
    cut->GetPoint(i, p);
    EXPECT_NEAR(p[2], 1.5, 1e-9);
    EXPECT_NEAR(values->GetTuple1(i), f(p[0], p[1], p[2]), 1e-9);
  }
  EXPECT_THROW(SliceSpec::parse("w:1").cut(image), Error);
  EXPECT_THROW(SliceSpec::parse("z:99").cut(image), Error);
  EXPECT_THROW(SliceSpec::parse("z:abc"), Error);
}

TEST(ArrayStatistics, AnalyticValues)
{
  // f = 2x + 3y - z + 1 over the grid: x in {1, 1.5, ..., 3}, y in {-1, 0, 1, 2}, z in {0, 2, 4};
  // mean = 2 * 2 + 3 * 0.5 - 2 + 1 = 4.5 (the means of the axes), range -3 .. 13.
  auto image = linearImage();
  const ArrayStatistics s = ArrayStatistics::compute(image, "f", 4);
  EXPECT_EQ(s.Count, 60);
  EXPECT_DOUBLE_EQ(s.Minimum, 2 * 1 + 3 * -1 - 4 + 1);
  EXPECT_DOUBLE_EQ(s.Maximum, 2 * 3 + 3 * 2 - 0 + 1);
  EXPECT_NEAR(s.Mean, 4.5, 1e-12);
  // Independent axes: var = 4 var(x) + 9 var(y) + var(z), var(x) = 0.5, var(y) = 1.25,
  // var(z) = 8/3.
  EXPECT_NEAR(s.StandardDeviation, std::sqrt(4 * 0.5 + 9 * 1.25 + 8.0 / 3.0), 1e-12);
  long long total = 0;
  for (long long n : s.Histogram)
  {
    total += n;
  }
  EXPECT_EQ(total, 60);
  EXPECT_DOUBLE_EQ(s.binEdge(4), s.Maximum);
  // Vector magnitude |(3, 4, z)|, z in {0, 2, 4}: 20 points each.
  const ArrayStatistics m = ArrayStatistics::compute(image, "v:magnitude", 2);
  EXPECT_NEAR(m.Mean, (5 + std::sqrt(29.0) + std::sqrt(41.0)) / 3, 1e-6);
  EXPECT_EQ(m.Histogram[0] + m.Histogram[1], 60);
  // z in {0, 2, 4} over two bins [0, 2) and [2, 4]: the top edge belongs to the last bin.
  EXPECT_EQ(ArrayStatistics::compute(image, "v:2", 2).Histogram[1], 40);
  EXPECT_THROW(ArrayStatistics::compute(image, "missing"), Error);
  EXPECT_THROW(ArrayStatistics::compute(image, "f", 0), Error);
  EXPECT_NE(s.toJson().find("\"histogram\""), std::string::npos);
}

TEST(ArrayStatistics, LasIntensityMatchesNumpy)
{
  ReaderRegistry registry;
  registerExplorationReaders(registry);
  vtkSmartPointer<vtkDataObject> data =
    registry.read(PARALLAX_TEST_DATA_DIR "/Exploration/simple.las");
  // laspy 2.5.4 + numpy: mean 76.39530516431925, std 62.3744453551098 and
  // np.histogram(intensity, bins=8, range=(0, 254)).
  const ArrayStatistics s =
    ArrayStatistics::compute(vtkDataSet::SafeDownCast(data), "Intensity", 8);
  EXPECT_NEAR(s.Mean, 76.39530516431925, 1e-9);
  EXPECT_NEAR(s.StandardDeviation, 62.3744453551098, 1e-9);
  const std::vector<long long> expected{ 368, 175, 118, 117, 158, 91, 27, 11 };
  EXPECT_EQ(s.Histogram, expected);
}
