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
