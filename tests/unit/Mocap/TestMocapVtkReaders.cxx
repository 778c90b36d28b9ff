// SPDX-License-Identifier: GPL-3.0-or-later
// The time-aware VTK readers: TIME_STEPS, markers per step with labels and validity, the
// trajectory and analog tables, the BVH skeleton as lines.
#include "pxC3DFile.h"
#include "vtkPxBvhReader.h"
#include "vtkPxMarkerTrialReader.h"

#include <gtest/gtest.h>

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace
{
std::string local(const std::string& name)
{
  return std::string(PARALLAX_TEST_DATA_DIR) + "/Mocap/" + name;
}

TEST(MocapVtkReaders, MarkerReaderAdvertisesTimeStepsAndGivesEachFrame)
{
  const std::string path = local("Eb015pi.c3d");
  const parallax::C3DFile ref = parallax::readC3D(path);
  vtkNew<vtkPxMarkerTrialReader> reader;
  reader->SetFileName(path.c_str());
  reader->UpdateInformation();
  vtkInformation* info = reader->GetOutputInformation(0);
  ASSERT_TRUE(info->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
  ASSERT_EQ(info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()), 450);
  const double* steps = info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  EXPECT_DOUBLE_EQ(steps[0], 0.0);
  EXPECT_DOUBLE_EQ(steps[449], 449.0 / 50.0);
  EXPECT_EQ(reader->GetNumberOfFrames(), 450);
  EXPECT_EQ(reader->GetNumberOfMarkers(), 26);

  for (std::size_t frame : { std::size_t(0), std::size_t(123), std::size_t(449) })
  {
    reader->UpdateTimeStep(steps[frame]);
    vtkPolyData* out = reader->GetOutput();
    ASSERT_EQ(out->GetNumberOfPoints(), 26);
    auto* labels = vtkStringArray::SafeDownCast(out->GetPointData()->GetAbstractArray("Label"));
    auto* valid = vtkUnsignedCharArray::SafeDownCast(out->GetPointData()->GetArray("Valid"));
    ASSERT_NE(labels, nullptr);
    ASSERT_NE(valid, nullptr);
    EXPECT_EQ(labels->GetValue(0), "RFT1");
    vtkIdType validCount = 0;
    for (vtkIdType m = 0; m < 26; ++m)
    {
      const bool ok = ref.Points.valid(frame, static_cast<std::size_t>(m));
      EXPECT_EQ(valid->GetValue(m), ok ? 1 : 0);
      validCount += ok ? 1 : 0;
      if (ok)
      {
        double p[3];
        out->GetPoint(m, p);
        EXPECT_FLOAT_EQ(
          static_cast<float>(p[0]), ref.Points.position(frame, static_cast<std::size_t>(m))[0]);
      }
    }
    EXPECT_EQ(out->GetNumberOfVerts(), validCount); // invalid markers have no vertex
    EXPECT_EQ(out->GetFieldData()->GetArray("Frame")->GetTuple1(0), static_cast<double>(frame + 1));
  }
  // A time between two frames gives the earlier one.
  reader->UpdateTimeStep(0.5 * (steps[10] + steps[11]));
  EXPECT_EQ(reader->GetOutput()->GetFieldData()->GetArray("Frame")->GetTuple1(0), 11.0);

  vtkTable* trajectories = reader->GetTrajectoriesOutput();
  ASSERT_EQ(trajectories->GetNumberOfRows(), 450);
  ASSERT_EQ(trajectories->GetNumberOfColumns(), 2 + 3 * 26);
  EXPECT_EQ(std::string(trajectories->GetColumn(2)->GetName()), "RFT1_X");
  EXPECT_NEAR(trajectories->GetValueByName(0, "RFT1_X").ToDouble(), 248.5833, 1e-3);
  vtkTable* analog = reader->GetAnalogOutput();
  EXPECT_EQ(analog->GetNumberOfRows(), 1800);
  EXPECT_EQ(analog->GetNumberOfColumns(), 17);
  EXPECT_NEAR(analog->GetValue(7, 3).ToDouble(), ref.Analog[7 * 16 + 2], 1e-6);
}

TEST(MocapVtkReaders, MarkerReaderReportsErrors)
{
  vtkNew<vtkPxMarkerTrialReader> reader;
  reader->SetFileName(local("badParameterOffset.c3d").c_str());
  vtkObject::GlobalWarningDisplayOff();
  reader->Update();
  vtkObject::GlobalWarningDisplayOn();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(reader->GetNumberOfMarkers(), 0);
  EXPECT_NE(reader->GetLastError().find("badParameterOffset.c3d"), std::string::npos)
    << reader->GetLastError();
}

// The ROTATION group as VTK data: poses per time step (oriented points) and whole trajectories
// as a table; the pelvis matrices of samples 1 and 100 are ezc3d 1.7.2's (TestC3DReader).
TEST(MocapVtkReaders, RotationsArePosesPerStepAndATable)
{
  const std::string path =
    std::string(PARALLAX_SHARED_DATA_DIR) + "/mocap/ezc3d-testFiles/C3DRotationExample.c3d";
  if (!std::filesystem::exists(path))
  {
    GTEST_SKIP() << "shared data file absent: " << path;
  }
  vtkNew<vtkPxMarkerTrialReader> reader;
  reader->SetFileName(path.c_str());
  reader->UpdateInformation();
  EXPECT_EQ(reader->GetFile().Rotations.count(), 21u);
  vtkInformation* info = reader->GetOutputInformation(3);
  ASSERT_TRUE(info->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
  ASSERT_EQ(info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()), 340);
  // Pelvis (rotation 1), sample 100: rows of the 4x4 matrix.
  const double pelvis100[12] = { 0.9988728,
    0.047416,
    -0.0022221,
    -273.2303162,
    -0.0474468,
    0.9987313,
    -0.0168705,
    693.9060059,
    0.0014194,
    0.016957,
    0.9998552,
    922.7565918 };
  reader->UpdateTimeStep(100.0 / 85.0);
  vtkPolyData* poses = reader->GetRotationsOutput();
  ASSERT_EQ(poses->GetNumberOfPoints(), 21);
  auto* labels = vtkStringArray::SafeDownCast(poses->GetPointData()->GetAbstractArray("Label"));
  ASSERT_NE(labels, nullptr);
  EXPECT_EQ(labels->GetValue(1), "pelvis_4X4");
  EXPECT_EQ(poses->GetFieldData()->GetArray("Frame")->GetTuple1(0), 101.0);
  double p[3];
  poses->GetPoint(1, p);
  vtkDataArray* orientation = poses->GetPointData()->GetArray("Orientation");
  vtkDataArray* axisX = poses->GetPointData()->GetArray("AxisX");
  vtkDataArray* axisZ = poses->GetPointData()->GetArray("AxisZ");
  ASSERT_NE(orientation, nullptr);
  ASSERT_NE(axisX, nullptr);
  ASSERT_NE(axisZ, nullptr);
  ASSERT_EQ(orientation->GetNumberOfComponents(), 9);
  for (int i = 0; i < 3; ++i)
  {
    EXPECT_NEAR(p[i], pelvis100[4 * i + 3], 1e-3);
    EXPECT_NEAR(axisX->GetComponent(1, i), pelvis100[4 * i + 0], 1e-5);
    EXPECT_NEAR(axisZ->GetComponent(1, i), pelvis100[4 * i + 2], 1e-5);
    for (int j = 0; j < 3; ++j)
    {
      EXPECT_NEAR(orientation->GetComponent(1, 3 * i + j), pelvis100[4 * i + j], 1e-5);
    }
  }
  // Sample 0: the pelvis is invalid (no vertex, NaN), the world body valid.
  reader->UpdateTimeStep(0.0);
  poses = reader->GetRotationsOutput();
  EXPECT_EQ(poses->GetPointData()->GetArray("Valid")->GetTuple1(1), 0.0);
  EXPECT_EQ(poses->GetPointData()->GetArray("Valid")->GetTuple1(0), 1.0);
  poses->GetPoint(1, p);
  EXPECT_TRUE(std::isnan(p[0]));
  vtkIdType validCount = 0;
  for (vtkIdType r = 0; r < 21; ++r)
  {
    validCount += poses->GetPointData()->GetArray("Valid")->GetTuple1(r) > 0.5 ? 1 : 0;
  }
  EXPECT_EQ(poses->GetNumberOfVerts(), validCount);
  EXPECT_LT(validCount, 21);

  // The whole trajectories: 2 + 21 x 13 columns, 340 rows, 78 invalid samples as NaN.
  vtkTable* table = reader->GetRotationTrajectoriesOutput();
  ASSERT_EQ(table->GetNumberOfRows(), 340);
  ASSERT_EQ(table->GetNumberOfColumns(), 2 + 21 * 13);
  EXPECT_NEAR(table->GetValueByName(100, "pelvis_4X4_PX").ToDouble(), -273.2303162, 1e-3);
  EXPECT_NEAR(table->GetValueByName(100, "pelvis_4X4_R01").ToDouble(), 0.047416, 1e-5);
  EXPECT_NEAR(table->GetValueByName(100, "Time").ToDouble(), 100.0 / 85.0, 1e-12);
  std::size_t nan = 0;
  for (vtkIdType r = 0; r < 21; ++r)
  {
    auto* column = vtkDataArray::SafeDownCast(table->GetColumn(2 + 13 * r + 9));
    ASSERT_NE(column, nullptr);
    for (vtkIdType k = 0; k < 340; ++k)
    {
      nan += std::isnan(column->GetTuple1(k)) ? 1 : 0;
    }
  }
  EXPECT_EQ(nan, 78u);

  // Markers only: the rotation outputs are empty.
  vtkNew<vtkPxMarkerTrialReader> markers;
  markers->SetFileName(local("Eb015pi.c3d").c_str());
  markers->Update();
  EXPECT_EQ(markers->GetRotationsOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(markers->GetRotationTrajectoriesOutput()->GetNumberOfRows(), 0);
  EXPECT_EQ(markers->GetFile().Points.markerCount(), 26u);
}

TEST(MocapVtkReaders, BvhReaderGivesTheSkeletonAsLines)
{
  std::filesystem::create_directories(PARALLAX_TEST_OUTPUT_DIR);
  const std::string path = std::string(PARALLAX_TEST_OUTPUT_DIR) + "/mocap-vtk.bvh";
  std::ofstream(path) << "HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition "
                         "Zposition\n JOINT B\n {\n  OFFSET 1 0 0\n  CHANNELS 1 Zrotation\n  End "
                         "Site\n  {\n   OFFSET 1 0 0\n  }\n }\n}\nMOTION\nFrames: 2\nFrame Time: "
                         "0.5\n0 0 0 0\n0 0 5 90\n";
  vtkNew<vtkPxBvhReader> reader;
  reader->SetFileName(path.c_str());
  reader->UpdateInformation();
  vtkInformation* info = reader->GetOutputInformation(0);
  ASSERT_EQ(info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()), 2);
  reader->UpdateTimeStep(0.5);
  vtkPolyData* out = reader->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), 3);
  EXPECT_EQ(out->GetNumberOfLines(), 2);
  double p[3];
  out->GetPoint(2, p);
  EXPECT_NEAR(p[0], 1.0, 1e-12);
  EXPECT_NEAR(p[1], 1.0, 1e-12);
  EXPECT_NEAR(p[2], 5.0, 1e-12);
}
} // namespace
