// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxLineChart.h"

#include "pxError.h"
#include "pxHeadlessRenderer.h"
#include "pxOffscreenWindow.h"

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkWindowToImageFilter.h>

namespace parallax
{
void LineChart::writePng(const std::string& path) const
{
  for (const auto& s : this->Lines)
  {
    if (s.Y.size() != this->X.size())
    {
      throw Error(path, "chart series '" + s.Name + "' has a different length than x");
    }
  }
  if (this->X.size() < 2)
  {
    throw Error(path, "a chart needs at least two points");
  }
  vtkNew<vtkTable> table;
  vtkNew<vtkDoubleArray> x;
  x->SetName(this->XLabel.c_str());
  for (double v : this->X)
  {
    x->InsertNextValue(v);
  }
  table->AddColumn(x);
  for (const auto& s : this->Lines)
  {
    vtkNew<vtkDoubleArray> y;
    y->SetName(s.Name.c_str());
    for (double v : s.Y)
    {
      y->InsertNextValue(v);
    }
    table->AddColumn(y);
  }

  OffscreenWindow window(this->Width, this->Height);
  vtkNew<vtkContextView> view;
  view->SetRenderWindow(window.window());
  view->GetRenderer()->SetBackground(1, 1, 1);
  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  chart->SetTitle(this->Title);
  chart->GetTitleProperties()->SetFontSize(18);
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle(this->XLabel);
  chart->GetAxis(vtkAxis::LEFT)->SetTitle(this->YLabel);
  chart->SetShowLegend(this->Lines.size() > 1);
  static const unsigned char colours[][3] = {
    { 31, 119, 180 }, { 214, 39, 40 }, { 44, 160, 44 }, { 148, 103, 189 }
  };
  for (std::size_t i = 0; i < this->Lines.size(); ++i)
  {
    vtkPlot* line = chart->AddPlot(vtkChart::LINE);
    line->SetInputData(table, 0, static_cast<vtkIdType>(i + 1));
    const auto* c = colours[i % 4];
    line->SetColor(c[0], c[1], c[2], 255);
    line->SetWidth(2.0);
  }
  window.window()->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window.window());
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->Update();
  HeadlessRenderer::writePng(grab->GetOutput(), path);
}
} // namespace parallax
