// SPDX-License-Identifier: GPL-3.0-or-later
// Offscreen (OSMesa) renders of interpenetrating translucent polygons: drawn in the BSP tree's
// back-to-front order with plain alpha blending, the image agrees with VTK's depth peeling at
// many peels (exact there); vtkDepthSortPolyData's centroid order does not.
#include "pxOffscreenWindow.h"
#include "vtkPxBSPDepthSortFilter.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDepthSortPolyData.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <string>
#include <utility>

namespace
{
constexpr int Size = 240;

/**
 * Three large quads that pierce each other pairwise (a "cyclic overlap", which no ordering of
 * whole polygons can draw correctly), each in its own colour.
 */
vtkSmartPointer<vtkPolyData> piercingQuads()
{
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> quads;
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetName("Colors");
  colours->SetNumberOfComponents(3);
  const std::array<std::array<double, 3>, 12> corners = { {
    // tilted about x: from z = -0.6 at y = -1 to z = +0.6 at y = +1
    { -1.0, -1.0, -0.6 },
    { 0.3, -1.0, -0.6 },
    { 0.3, 1.0, 0.6 },
    { -1.0, 1.0, 0.6 },
    // tilted about y
    { -0.7, -0.8, 0.6 },
    { 1.0, -0.8, -0.6 },
    { 1.0, 0.5, -0.6 },
    { -0.7, 0.5, 0.6 },
    // tilted about the diagonal
    { -0.8, -0.2, -0.5 },
    { 0.6, -1.0, 0.5 },
    { 0.9, 0.9, 0.4 },
    { -0.5, 0.9, -0.6 },
  } };
  for (const auto& c : corners)
  {
    points->InsertNextPoint(c.data());
  }
  const unsigned char rgb[3][3] = { { 230, 40, 40 }, { 40, 200, 40 }, { 40, 60, 230 } };
  for (vtkIdType q = 0; q < 3; ++q)
  {
    const vtkIdType ids[4] = { 4 * q, 4 * q + 1, 4 * q + 2, 4 * q + 3 };
    quads->InsertNextCell(4, ids);
    colours->InsertNextTypedTuple(rgb[q]);
  }
  poly->SetPoints(points);
  poly->SetPolys(quads);
  poly->GetCellData()->SetScalars(colours);
  return poly;
}

/**
 * Render polygons translucent (opacity 0.5, unlit cell colours): with depth peeling, or with
 * plain alpha blending in the order of the cells.
 */
vtkSmartPointer<vtkImageData> render(vtkPolyData* polygons, bool peeling)
{
  parallax::OffscreenWindow offscreen(Size, Size);
  vtkGenericOpenGLRenderWindow* window = offscreen.window();
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  window->AddRenderer(renderer);
  window->SetAlphaBitPlanes(1);
  window->SetMultiSamples(0);
  renderer->SetUseDepthPeeling(peeling);
  renderer->SetMaximumNumberOfPeels(64);
  renderer->SetOcclusionRatio(0.0);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(polygons);
  mapper->SetScalarModeToUseCellData();
  mapper->SetColorModeToDirectScalars();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetOpacity(0.5);
  actor->GetProperty()->LightingOff();
  actor->GetProperty()->BackfaceCullingOff();
  if (!peeling)
  {
    // Without peeling VTK 9.1 blends translucent actors order-independently (weighted OIT, an
    // approximation). Drawn in the opaque pass instead, with blending on, the cells composite
    // in their order: what the painter's order is for.
    actor->ForceOpaqueOn();
  }
  renderer->AddActor(actor);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0.3, 0.2, 6);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(30);
  renderer->ResetCameraClippingRange();
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}

/** Share of pixels whose colour differs by more than 6/255 in some channel. */
double differingShare(vtkImageData* a, vtkImageData* b)
{
  auto* pa = vtkUnsignedCharArray::SafeDownCast(a->GetPointData()->GetScalars());
  auto* pb = vtkUnsignedCharArray::SafeDownCast(b->GetPointData()->GetScalars());
  EXPECT_EQ(pa->GetNumberOfTuples(), pb->GetNumberOfTuples());
  vtkIdType differ = 0;
  const int components = pa->GetNumberOfComponents();
  for (vtkIdType i = 0; i < pa->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (std::abs(int(pa->GetValue(components * i + c)) - int(pb->GetValue(components * i + c))) >
          6)
      {
        ++differ;
        break;
      }
    }
  }
  return static_cast<double>(differ) / static_cast<double>(pa->GetNumberOfTuples());
}

/** Share of pixels that are not the white background. */
double coveredShare(vtkImageData* image)
{
  auto* p = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  const int components = p->GetNumberOfComponents();
  vtkIdType covered = 0;
  for (vtkIdType i = 0; i < p->GetNumberOfTuples(); ++i)
  {
    covered += p->GetValue(components * i) < 250 || p->GetValue(components * i + 1) < 250 ||
               p->GetValue(components * i + 2) < 250;
  }
  return static_cast<double>(covered) / static_cast<double>(p->GetNumberOfTuples());
}
} // namespace

TEST(BSPTranslucency, BackToFrontOrderMatchesDepthPeelingCentroidSortDoesNot)
{
  vtkSmartPointer<vtkPolyData> quads = piercingQuads();
  const double eye[3] = { 0.3, 0.2, 6 };

  vtkNew<vtkPxBSPDepthSortFilter> bsp;
  bsp->SetInputData(quads);
  bsp->SetEyePosition(eye);
  bsp->Update();
  ASSERT_GT(bsp->GetOutput()->GetNumberOfCells(), 3) << "the cyclic overlap needs splits";

  vtkNew<vtkDepthSortPolyData> centroid;
  centroid->SetInputData(quads);
  centroid->SetDirectionToSpecifiedVector();
  centroid->SetVector(-eye[0], -eye[1], -eye[2]);
  centroid->SetOrigin(eye[0], eye[1], eye[2]);
  centroid->SetDepthSortModeToParametricCenter();
  centroid->Update();

  auto peeled = render(quads, true);
  auto sorted = render(bsp->GetOutput(), false);
  auto centroidSorted = render(centroid->GetOutput(), false);
  ASSERT_GT(coveredShare(peeled), 0.2) << "nothing was drawn";

  if (std::getenv("PX_WRITE_IMAGES"))
  {
    const std::pair<const char*, vtkImageData*> images[] = {
      { "peeled", peeled }, { "bsp", sorted }, { "centroid", centroidSorted }
    };
    for (const auto& [name, image] : images)
    {
      vtkNew<vtkPNGWriter> png;
      png->SetInputData(image);
      png->SetFileName((std::string(PARALLAX_TEST_OUTPUT_DIR) + "/bsp-" + name + ".png").c_str());
      png->Write();
    }
  }
  const double bspError = differingShare(sorted, peeled);
  const double centroidError = differingShare(centroidSorted, peeled);
  RecordProperty("bsp_differing_share", std::to_string(bspError));
  RecordProperty("centroid_differing_share", std::to_string(centroidError));
  // BSP order: the same image as exact depth peeling, but for a few rasterisation differences
  // along the split lines.
  EXPECT_LT(bspError, 0.003);
  // Centroid order draws whole polygons and gets part of every overlap wrong.
  EXPECT_GT(centroidError, 0.03);
}
