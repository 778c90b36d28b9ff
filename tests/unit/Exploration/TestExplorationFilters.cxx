// SPDX-License-Identifier: GPL-3.0-or-later
// The exploration filters of the filter registry against VTK's direct use.
#include "pxExplorationFilters.h"
#include "pxFilterRegistry.h"

#include <vtkBox.h>
#include <vtkDataSet.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkTableBasedClipDataSet.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataReader.h>

#include <gtest/gtest.h>

#include <string>

using namespace parallax;

namespace
{
const std::string Series = PARALLAX_TEST_DATA_DIR "/Exploration/timeseries/";

vtkSmartPointer<vtkPolyData> readVtp(const std::string& file)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(reader->GetOutput());
  return out;
}
} // namespace

// The "clip_box" filter (scene files, `parallax apply`, Filters menu) equals VTK's direct use.
TEST(ExplorationFilters, ClipBoxEqualsVtkDirectUse)
{
  registerExplorationFilters();
  vtkSmartPointer<vtkPolyData> plane = readVtp(Series + "wave_000.vtp"); // x 0..4, y 0..3
  FilterParameters p;
  p.Numbers["min"] = { 0.5, 0.5, -1 };
  p.Numbers["max"] = { 2.5, 2.0, 1 };
  vtkSmartPointer<vtkDataObject> out = FilterRegistry::instance().apply("clip_box", p, plane);
  vtkNew<vtkBox> box;
  box->SetBounds(0.5, 2.5, 0.5, 2.0, -1, 1);
  vtkNew<vtkTableBasedClipDataSet> direct;
  direct->SetInputData(plane);
  direct->SetClipFunction(box);
  direct->InsideOutOn();
  direct->Update();
  auto* got = vtkDataSet::SafeDownCast(out);
  ASSERT_NE(got, nullptr);
  ASSERT_EQ(got->GetNumberOfPoints(), direct->GetOutput()->GetNumberOfPoints());
  ASSERT_EQ(got->GetNumberOfCells(), direct->GetOutput()->GetNumberOfCells());
  ASSERT_GT(got->GetNumberOfCells(), 0);
  for (vtkIdType i = 0; i < got->GetNumberOfPoints(); ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_EQ(got->GetPoint(i)[k], direct->GetOutput()->GetPoint(i)[k]);
    }
  }
  // Everything kept lies in the box, and its bounds are the box's (the plane is cut there).
  double b[6];
  got->GetBounds(b);
  EXPECT_NEAR(b[0], 0.5, 1e-6);
  EXPECT_NEAR(b[1], 2.5, 1e-6);
  EXPECT_NEAR(b[2], 0.5, 1e-6);
  EXPECT_NEAR(b[3], 2.0, 1e-6);
  // Inverted: the rest of the plane.
  p.Numbers["invert"] = { 1 };
  vtkSmartPointer<vtkDataObject> rest = FilterRegistry::instance().apply("clip_box", p, plane);
  auto* outside = vtkDataSet::SafeDownCast(rest);
  ASSERT_NE(outside, nullptr);
  outside->GetBounds(b);
  EXPECT_NEAR(b[0], 0.0, 1e-9);
  EXPECT_NEAR(b[1], 4.0, 1e-9);
  EXPECT_NE(FilterRegistry::instance().find("clip_box"), nullptr);
}
