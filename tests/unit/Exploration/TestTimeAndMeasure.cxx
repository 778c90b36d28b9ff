// SPDX-License-Identifier: GPL-3.0-or-later
// Time-varying data (.pvd collections, vtkPxPVDReader), the colour range over time against an
// independent per-step computation, the scene section's "range": "over_time", and distance and
// angle measurement against analytic values.
#include "pxColorMapping.h"
#include "pxError.h"
#include "pxExplorationReaders.h"
#include "pxExplorationSection.h"
#include "pxMeasure.h"
#include "pxReaderRegistry.h"
#include "pxTimeRange.h"
#include "vtkPxPVDReader.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkInformation.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

using namespace parallax;

namespace
{
const std::string Series = PARALLAX_TEST_DATA_DIR "/Exploration/timeseries/";

ReaderRegistry& registry()
{
  // TimeRange::ofFile opens files through the process-wide registry, as the CLI and app do.
  static const bool registered = []
  {
    registerExplorationReaders(ReaderRegistry::instance());
    return true;
  }();
  (void)registered;
  static ReaderRegistry r = []
  {
    ReaderRegistry reg;
    ReaderRegistry::registerBuiltins(reg);
    registerExplorationReaders(reg);
    return reg;
  }();
  return r;
}

vtkSmartPointer<vtkPolyData> readVtp(const std::string& file)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(reader->GetOutput());
  return out;
}

/** Independent per-file range: plain loops over the array read by vtkXMLPolyDataReader. */
std::array<double, 2> directRange(vtkPolyData* poly, const char* name, bool cell, int component)
{
  vtkDataArray* a =
    cell ? poly->GetCellData()->GetArray(name) : poly->GetPointData()->GetArray(name);
  EXPECT_NE(a, nullptr) << name;
  std::array<double, 2> r{ std::numeric_limits<double>::max(),
    -std::numeric_limits<double>::max() };
  for (vtkIdType i = 0; a && i < a->GetNumberOfTuples(); ++i)
  {
    double v = 0.0;
    if (component >= 0 || a->GetNumberOfComponents() == 1)
    {
      v = a->GetComponent(i, std::max(component, 0)); // a scalar's "magnitude" is its value
    }
    else
    {
      double t[3] = { 0, 0, 0 };
      for (int c = 0; c < a->GetNumberOfComponents(); ++c)
      {
        t[c] = a->GetComponent(i, c);
      }
      v = vtkMath::Norm(t);
    }
    r[0] = std::min(r[0], v);
    r[1] = std::max(r[1], v);
  }
  return r;
}

void writePvd(const std::string& path,
  const std::vector<std::pair<double, std::string>>& steps,
  const std::string& extra = "")
{
  std::ofstream out(path);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n"
         "<Collection>\n";
  for (const auto& [t, file] : steps)
  {
    out << "<DataSet timestep=\"" << t << "\" " << extra << " file=\"" << file << "\"/>\n";
  }
  out << "</Collection>\n</VTKFile>\n";
}
} // namespace

TEST(PvdReader, AdvertisesSortedTimeStepsAndReadsEachStep)
{
  vtkNew<vtkPxPVDReader> reader;
  reader->SetFileName((Series + "wave.pvd").c_str());
  reader->UpdateInformation();
  vtkInformation* info = reader->GetOutputInformation(0);
  ASSERT_TRUE(info->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
  ASSERT_EQ(info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()), 3);
  const double* t = info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  EXPECT_EQ(t[0], 0.0); // listed as 1.5, 0, 0.5 in the file
  EXPECT_EQ(t[1], 0.5);
  EXPECT_EQ(t[2], 1.5);
  const double* range = info->Get(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  EXPECT_EQ(range[0], 0.0);
  EXPECT_EQ(range[1], 1.5);
  const char* files[] = { "wave_000.vtp", "wave_001.vtp", "wave_002.vtp" };
  for (int i = 0; i < 3; ++i)
  {
    reader->UpdateTimeStep(t[i]);
    auto* poly = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
    ASSERT_NE(poly, nullptr);
    EXPECT_EQ(reader->GetCurrentStep(), i);
    EXPECT_EQ(poly->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()), t[i]);
    vtkSmartPointer<vtkPolyData> direct = readVtp(Series + files[i]);
    vtkDataArray* h = poly->GetPointData()->GetArray("height");
    ASSERT_NE(h, nullptr);
    ASSERT_EQ(h->GetNumberOfTuples(), 20);
    for (vtkIdType p = 0; p < 20; ++p)
    {
      // height = (1 + t) sin(x + t), written by make_timeseries.py
      const double x = poly->GetPoint(p)[0];
      EXPECT_NEAR(h->GetComponent(p, 0), (1 + t[i]) * std::sin(x + t[i]), 1e-12);
      EXPECT_EQ(
        h->GetComponent(p, 0), direct->GetPointData()->GetArray("height")->GetComponent(p, 0));
    }
  }
  // A time between steps shows the last step at or before it; before the first, the first.
  reader->UpdateTimeStep(1.2);
  EXPECT_EQ(reader->GetCurrentStep(), 1);
  reader->UpdateTimeStep(-5.0);
  EXPECT_EQ(reader->GetCurrentStep(), 0);
  // Through the registry (info, render, scene files): the first step.
  vtkSmartPointer<vtkDataObject> first = registry().read(Series + "wave.pvd");
  auto* poly = vtkPolyData::SafeDownCast(first);
  ASSERT_NE(poly, nullptr);
  EXPECT_EQ(poly->GetNumberOfPoints(), 20);
  EXPECT_EQ(poly->GetCellData()->GetArray("pressure")->GetRange()[1], 11.0);
}

TEST(PvdReader, BadCollectionsFailNamingTheFile)
{
  const std::string dir = PARALLAX_TEST_OUTPUT_DIR "/exploration-pvd-errors/";
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(
    Series + "wave_000.vtp", dir + "a.vtp", std::filesystem::copy_options::overwrite_existing);
  auto expectError = [](const std::string& file, const std::string& part)
  {
    try
    {
      registry().read(file);
      ADD_FAILURE() << file << " was read";
    }
    catch (const Error& e)
    {
      const std::string what = e.what();
      EXPECT_NE(what.find(file), std::string::npos) << what;
      EXPECT_NE(what.find(part), std::string::npos) << what;
    }
  };
  writePvd(dir + "missing.pvd", { { 0.0, "a.vtp" }, { 1.0, "gone.vtp" } });
  expectError(dir + "missing.pvd", "gone.vtp");
  writePvd(dir + "parts.pvd", { { 0.0, "a.vtp" } }, "part=\"1\"");
  expectError(dir + "parts.pvd", "several parts");
  writePvd(dir + "twice.pvd", { { 0.0, "a.vtp" }, { 0.0, "a.vtp" } });
  expectError(dir + "twice.pvd", "two data sets for time 0");
  writePvd(dir + "empty.pvd", {});
  expectError(dir + "empty.pvd", "no DataSet");
  {
    std::ofstream(dir + "notxml.pvd") << "this is not XML\n";
  }
  expectError(dir + "notxml.pvd", "XML");
  {
    std::ofstream(dir + "other.pvd") << "<?xml version=\"1.0\"?><VTKFile type=\"PolyData\"/>\n";
  }
  expectError(dir + "other.pvd", "not a VTK collection");
}

// The range over time equals the union of ranges computed independently file by file.
TEST(TimeRange, EqualsIndependentPerStepRanges)
{
  registry();
  const std::string dir = PARALLAX_TEST_OUTPUT_DIR "/exploration-timerange/";
  std::filesystem::create_directories(dir);
  std::mt19937 random(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  const std::vector<double> times = { 0.25, 1.0, 2.5, 4.0 };
  std::vector<std::pair<double, std::string>> steps;
  for (std::size_t s = 0; s < times.size(); ++s)
  {
    vtkNew<vtkPoints> points;
    vtkNew<vtkDoubleArray> scalar, vector;
    scalar->SetName("temperature");
    vector->SetName("velocity");
    vector->SetNumberOfComponents(3);
    for (int i = 0; i < 200; ++i)
    {
      points->InsertNextPoint(i, 0, 0);
      scalar->InsertNextValue(100.0 * times[s] + 15.0 * normal(random));
      vector->InsertNextTuple3(normal(random) * times[s], normal(random), 2.0 * normal(random));
    }
    vtkNew<vtkPolyData> poly;
    poly->SetPoints(points);
    poly->GetPointData()->AddArray(scalar);
    poly->GetPointData()->AddArray(vector);
    const std::string file = "step" + std::to_string(s) + ".vtp";
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName((dir + file).c_str());
    writer->SetInputData(poly);
    ASSERT_EQ(writer->Write(), 1);
    steps.emplace_back(times[s], file);
  }
  std::reverse(steps.begin(), steps.end());
  writePvd(dir + "run.pvd", steps);

  struct Case
  {
    const char* Spec;
    const char* Array;
    int Component;
  };
  for (const Case& c : { Case{ "temperature", "temperature", -1 },
         Case{ "velocity", "velocity", -1 },
         Case{ "velocity:0", "velocity", 0 },
         Case{ "point:velocity:z", "velocity", 2 } })
  {
    std::array<double, 2> expected{ std::numeric_limits<double>::max(),
      -std::numeric_limits<double>::max() };
    std::vector<std::array<double, 2>> perStep;
    for (std::size_t s = 0; s < times.size(); ++s)
    {
      const auto r = directRange(
        readVtp(dir + "step" + std::to_string(s) + ".vtp"), c.Array, false, c.Component);
      perStep.push_back(r);
      expected[0] = std::min(expected[0], r[0]);
      expected[1] = std::max(expected[1], r[1]);
    }
    const TimeRange got = TimeRange::ofFile(dir + "run.pvd", ColorBy::parse(c.Spec));
    ASSERT_EQ(got.Times, times) << c.Spec;
    ASSERT_EQ(got.PerStep.size(), times.size());
    for (std::size_t s = 0; s < times.size(); ++s)
    {
      EXPECT_NEAR(got.PerStep[s][0], perStep[s][0], 1e-12) << c.Spec << " step " << s;
      EXPECT_NEAR(got.PerStep[s][1], perStep[s][1], 1e-12) << c.Spec << " step " << s;
    }
    EXPECT_NEAR(got.Range[0], expected[0], 1e-12) << c.Spec;
    EXPECT_NEAR(got.Range[1], expected[1], 1e-12) << c.Spec;
  }
  // The temperature drifts upwards, so the range over time is wider than any one step's.
  const TimeRange t = TimeRange::ofFile(dir + "run.pvd", ColorBy::parse("temperature"));
  EXPECT_LT(t.Range[0], t.PerStep.back()[0]);
  EXPECT_GT(t.Range[1], t.PerStep.front()[1]);
}

TEST(TimeRange, AnalyticRangeOfTheTestSeries)
{
  registry();
  // height = (1 + t) sin(x + t), x = 0..4, t in {0, 0.5, 1.5}.
  double lo = 1e300, hi = -1e300;
  for (double t : { 0.0, 0.5, 1.5 })
  {
    for (int x = 0; x <= 4; ++x)
    {
      lo = std::min(lo, (1 + t) * std::sin(x + t));
      hi = std::max(hi, (1 + t) * std::sin(x + t));
    }
  }
  const TimeRange h = TimeRange::ofFile(Series + "wave.pvd", ColorBy::parse("height"));
  EXPECT_NEAR(h.Range[0], lo, 1e-12);
  EXPECT_NEAR(h.Range[1], hi, 1e-12);
  EXPECT_NEAR(h.Range[0], -2.4438252941627425, 1e-12);
  // pressure = 10 t + cell id (0..11): 0 .. 26.
  const TimeRange p = TimeRange::ofFile(Series + "wave.pvd", ColorBy::parse("cell:pressure"));
  EXPECT_DOUBLE_EQ(p.Range[0], 0.0);
  EXPECT_DOUBLE_EQ(p.Range[1], 26.0);
  // A file without time steps: one step, the data's range.
  const TimeRange one = TimeRange::ofFile(Series + "wave_001.vtp", ColorBy::parse("height"));
  EXPECT_TRUE(one.Times.empty());
  ASSERT_EQ(one.PerStep.size(), 1u);
  EXPECT_NEAR(one.Range[0], -1.4662951764976455, 1e-12);
  // An array missing at a step is an error naming the file and the step.
  try
  {
    TimeRange::ofFile(Series + "wave.pvd", ColorBy::parse("nonsense"));
    ADD_FAILURE() << "no error";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("wave.pvd at time 0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("nonsense"), std::string::npos) << e.what();
  }
}

TEST(ExplorationSection, RangeOverTime)
{
  ExplorationSection s;
  s.ColorBy = "height";
  s.RangeOverTime = true;
  EXPECT_NE(s.toJson().find("\"over_time\""), std::string::npos) << s.toJson();
  const ExplorationSection back = ExplorationSection::fromJson(s.toJson(), "test");
  EXPECT_TRUE(back.RangeOverTime);
  EXPECT_FALSE(back.Range);
  EXPECT_EQ(back, s);
  EXPECT_FALSE(back.view().Range);
  EXPECT_THROW(ExplorationSection::fromJson(R"({"color_by": "h", "range": "later"})", "t"), Error);
  try
  {
    ExplorationSection::fromJson(R"({"range": "over_time"})", "'wave' exploration");
    ADD_FAILURE();
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("color_by"), std::string::npos) << e.what();
  }
}

TEST(Measure, DistanceAndAngleAgainstAnalyticValues)
{
  EXPECT_DOUBLE_EQ(Measure::distance({ 0, 0, 0 }, { 3, 4, 0 }), 5.0);
  EXPECT_DOUBLE_EQ(Measure::distance({ 1, 2, 3 }, { 3, 5, 9 }), 7.0); // 2, 3, 6
  EXPECT_NEAR(Measure::angleDegrees({ 1, 0, 0 }, { 0, 0, 0 }, { 0, 1, 0 }), 90.0, 1e-12);
  EXPECT_NEAR(Measure::angleDegrees({ 2, 0, 0 }, { 0, 0, 0 }, { 1, 1, 0 }), 45.0, 1e-12);
  EXPECT_NEAR(Measure::angleDegrees({ 1, 0, 0 }, { 0, 0, 0 }, { -1, 0, 0 }), 180.0, 1e-12);
  EXPECT_NEAR(Measure::angleDegrees({ 1, 1, 1 }, { 1, 1, 0 }, { 1, 1, 5 }), 0.0, 1e-12);
  // The angle of an equilateral triangle, away from the origin.
  EXPECT_NEAR(Measure::angleDegrees({ 10, 0, 0 }, { 11, std::sqrt(3.0), 5 }, { 12, 0, 0 }),
    vtkMath::DegreesFromRadians(std::acos((-1.0 + 3.0 + 25.0) / (1.0 + 3.0 + 25.0))),
    1e-10);
  EXPECT_THROW(Measure::angleDegrees({ 0, 0, 0 }, { 0, 0, 0 }, { 1, 0, 0 }), Error);

  vtkSmartPointer<vtkPolyData> wave = readVtp(Series + "wave_000.vtp");
  const Measure::Point p0 = Measure::point(wave, "id:0", "--distance");
  const Measure::Point p19 = Measure::point(wave, "19", "--distance");
  EXPECT_DOUBLE_EQ(Measure::distance(p0, p19), 5.0); // corners (0,0,0) and (4,3,0)
  EXPECT_EQ(Measure::point(nullptr, "1.5,-2,3e1", "--angle"), (Measure::Point{ 1.5, -2, 30 }));
  EXPECT_THROW(Measure::point(wave, "id:20", "--distance"), Error);
  EXPECT_THROW(Measure::point(nullptr, "id:0", "--distance"), Error);
  EXPECT_THROW(Measure::point(wave, "1,2", "--distance"), Error);
  EXPECT_THROW(Measure::point(wave, "id:x", "--distance"), Error);
}
