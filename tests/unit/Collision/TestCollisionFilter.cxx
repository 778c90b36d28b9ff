// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkPxCollisionFilter.h"

#include <vtkCellData.h>
#include <vtkCubeSource.h>
#include <vtkDataArray.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

namespace
{
double flagged(vtkPolyData* data)
{
  vtkDataArray* flags = data->GetCellData()->GetArray("Colliding");
  double sum = 0;
  for (vtkIdType i = 0; flags && i < flags->GetNumberOfTuples(); ++i)
  {
    sum += flags->GetTuple1(i);
  }
  return sum;
}
} // namespace

TEST(CollisionFilter, FlagsCollidingTrianglesAndContacts)
{
  vtkNew<vtkCubeSource> a; // unit cube around the origin: 6 quads -> 12 triangles
  vtkNew<vtkCubeSource> b;
  vtkNew<vtkMatrix4x4> move;
  move->SetElement(0, 3, 0.5); // overlapping by half along x
  move->SetElement(1, 3, 0.25);
  move->SetElement(2, 3, 0.125);
  vtkNew<vtkPxCollisionFilter> filter;
  filter->SetInputConnection(0, a->GetOutputPort());
  filter->SetInputConnection(1, b->GetOutputPort());
  filter->SetMatrix0(move);
  filter->Update();
  EXPECT_TRUE(filter->GetCollide());
  EXPECT_FALSE(filter->GetContained());
  EXPECT_GT(filter->GetNumberOfPairs(), 0);
  auto* out0 = vtkPolyData::SafeDownCast(filter->GetOutputDataObject(0));
  auto* out1 = vtkPolyData::SafeDownCast(filter->GetOutputDataObject(1));
  auto* contacts = vtkPolyData::SafeDownCast(filter->GetOutputDataObject(2));
  ASSERT_EQ(out0->GetNumberOfCells(), 12);
  EXPECT_GT(flagged(out0), 0.0);
  EXPECT_LT(flagged(out0), 12.0); // the moved cube's +x face (x = 1) lies outside B
  EXPECT_GT(flagged(out1), 0.0);
  EXPECT_GT(contacts->GetNumberOfLines(), 0);
  // Moving the matrix re-executes: apart now.
  move->SetElement(0, 3, 3.0);
  filter->Update();
  EXPECT_FALSE(filter->GetCollide());
  EXPECT_EQ(flagged(vtkPolyData::SafeDownCast(filter->GetOutputDataObject(0))), 0.0);
  EXPECT_EQ(vtkPolyData::SafeDownCast(filter->GetOutputDataObject(2))->GetNumberOfLines(), 0);
}
