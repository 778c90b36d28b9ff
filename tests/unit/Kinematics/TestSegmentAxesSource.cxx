// SPDX-License-Identifier: GPL-3.0-or-later
// vtkPxSegmentAxesSource: three coloured lines per valid pose along the columns of R.
#include "vtkPxSegmentAxesSource.h"

#include <gtest/gtest.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

TEST(SegmentAxesSource, LinesFollowTheRotationColumns)
{
  vtkNew<vtkPxSegmentAxesSource> source;
  source->SetAxisLength(10.0);
  // 90 degrees about z: the segment's x axis points along lab y.
  source->AddPose({ 0, -1, 0, 1, 0, 0, 0, 0, 1 }, { 1, 2, 3 });
  source->AddPose({ 1, 0, 0, 0, 1, 0, 0, 0, 1 }, { 0, 0, 0 }, false);
  source->AddPose({ 1, 0, 0, 0, 1, 0, 0, 0, 1 }, { 5, 5, 5 });
  source->Update();
  vtkPolyData* out = source->GetOutput();
  EXPECT_EQ(out->GetNumberOfLines(), 6); // the invalid pose is skipped
  EXPECT_EQ(out->GetNumberOfPoints(), 8);
  double p[3];
  out->GetPoint(0, p);
  EXPECT_DOUBLE_EQ(p[0], 1.0);
  out->GetPoint(1, p); // tip of the x axis
  EXPECT_DOUBLE_EQ(p[0], 1.0);
  EXPECT_DOUBLE_EQ(p[1], 12.0);
  EXPECT_DOUBLE_EQ(p[2], 3.0);
  out->GetPoint(2, p); // tip of the y axis: -x
  EXPECT_DOUBLE_EQ(p[0], -9.0);
  vtkDataArray* colors = out->GetCellData()->GetArray("Colors");
  ASSERT_NE(colors, nullptr);
  EXPECT_GT(colors->GetComponent(0, 0), colors->GetComponent(0, 1)); // x red
  EXPECT_GT(colors->GetComponent(2, 2), colors->GetComponent(2, 0)); // z blue
  vtkDataArray* segment = out->GetCellData()->GetArray("Segment");
  ASSERT_NE(segment, nullptr);
  EXPECT_EQ(segment->GetComponent(3, 0), 2.0);
  source->ClearPoses();
  source->Update();
  EXPECT_EQ(source->GetOutput()->GetNumberOfLines(), 0);
}
