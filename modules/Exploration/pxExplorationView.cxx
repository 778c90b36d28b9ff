// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxExplorationView.h"

#include "pxColorMap.h"
#include "pxColorMapping.h"
#include "pxError.h"
#include "pxImageSlice.h"
#include "pxVolumePresets.h"

#include <vtkActor.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkImageSlice.h>
#include <vtkLookupTable.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkOutlineFilter.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkVolume.h>

#include <cmath>

namespace parallax
{
namespace
{
/**
 * Refill table (its range and scale kept) with 256 entries sampled from an edited transfer
 * function: colours from its colour points, alpha from its opacity points (absolute values).
 */
void fillFromTransfer(vtkLookupTable* table, const TransferFunctionPreset& transfer)
{
  vtkNew<vtkColorTransferFunction> colour;
  for (const auto& c : transfer.Colors)
  {
    colour->AddRGBPoint(c[0], c[1], c[2], c[3]);
  }
  vtkNew<vtkPiecewiseFunction> opacity;
  for (const auto& o : transfer.Opacities)
  {
    opacity->AddPoint(o[0], o[1]);
  }
  double range[2];
  table->GetTableRange(range);
  const bool log = table->GetScale() == VTK_SCALE_LOG10;
  const int n = 256;
  table->IndexedLookupOff();
  table->SetNumberOfTableValues(n);
  for (int i = 0; i < n; ++i)
  {
    const double t = i / static_cast<double>(n - 1);
    const double v =
      log ? std::pow(10.0, std::log10(range[0]) + t * (std::log10(range[1]) - std::log10(range[0])))
          : range[0] + t * (range[1] - range[0]);
    double rgb[3];
    colour->GetColor(v, rgb);
    table->SetTableValue(i, rgb[0], rgb[1], rgb[2], opacity->GetValue(v));
  }
  table->Modified();
}
} // namespace

ExplorationView::Outcome ExplorationView::apply(vtkRenderer* renderer,
  vtkActor* actor,
  vtkDataObject* data,
  bool addScalarBar) const
{
  Outcome outcome;
  auto* mapper = actor ? vtkPolyDataMapper::SafeDownCast(actor->GetMapper()) : nullptr;
  if (!mapper)
  {
    outcome.Skipped = "no surface mapper";
    return outcome;
  }
  vtkPolyData* surface = mapper->GetInput();
  std::optional<::parallax::ColorBy> spec;
  if (!this->ColorBy.empty())
  {
    spec = ::parallax::ColorBy::parse(this->ColorBy);
    spec->Map = this->ColorMap.empty() ? "viridis" : this->ColorMap;
    spec->Range = this->Range;
    spec->LogScale = this->LogScale;
  }
  else
  {
    ColorMap::preset(this->ColorMap.empty() ? "viridis" : this->ColorMap); // validate the name
  }
  vtkMatrix4x4* matrix = actor->GetUserMatrix();
  std::optional<ColorMapping> used;

  auto* image = vtkImageData::SafeDownCast(data);
  if (this->needsData())
  {
    if (!image || !image->GetPointData()->GetScalars())
    {
      outcome.Skipped = "not image data with scalars (volumes and slices need a volume)";
    }
    else
    {
      if (spec && !image->GetPointData()->GetArray(spec->Array.c_str()))
      {
        ColorMapping::findArray(image, *spec); // throws, listing the arrays
      }
      vtkNew<vtkOutlineFilter> outline;
      outline->SetInputData(image);
      outline->Update();
      auto frame = vtkSmartPointer<vtkPolyData>::New();
      frame->ShallowCopy(outline->GetOutput());
      mapper->SetInputData(frame);
      mapper->ScalarVisibilityOff();
      actor->GetProperty()->SetColor(0.8, 0.8, 0.8);
      actor->GetProperty()->SetRepresentationToWireframe();
      actor->GetProperty()->LightingOff();
      if (this->Volume)
      {
        vtkSmartPointer<vtkImageData> source = image;
        if (spec)
        {
          source = vtkSmartPointer<vtkImageData>::New();
          source->ShallowCopy(image);
          source->GetPointData()->SetActiveScalars(spec->Array.c_str());
        }
        vtkSmartPointer<vtkVolume> volume =
          this->Transfer ? this->Transfer->makeVolume(source)
                         : TransferFunctionPreset::makeVolume(source, this->VolumePreset);
        volume->SetUserMatrix(matrix);
        renderer->AddVolume(volume);
        outcome.Props.push_back(volume);
        outcome.Volume = true;
      }
      for (const std::string& text : this->Slices)
      {
        const SliceSpec slice = SliceSpec::parse(text);
        slice.check(image);
        ::parallax::ColorBy sliceSpec;
        if (spec)
        {
          sliceSpec = *spec;
        }
        else
        {
          sliceSpec.Array = image->GetPointData()->GetScalars()->GetName()
                              ? image->GetPointData()->GetScalars()->GetName()
                              : "";
          sliceSpec.Map = this->ColorMap.empty() ? "grey" : this->ColorMap;
          sliceSpec.Range = this->Range;
          sliceSpec.LogScale = this->LogScale;
          if (sliceSpec.Array.empty())
          {
            image->GetPointData()->GetScalars()->SetName("scalars");
            sliceSpec.Array = "scalars";
          }
        }
        if (this->WindowLevel)
        {
          const double window = (*this->WindowLevel)[0], level = (*this->WindowLevel)[1];
          if (!(window > 0.0))
          {
            throw Error("window/level", "the window must be positive");
          }
          sliceSpec.Range = std::array<double, 2>{ level - 0.5 * window, level + 0.5 * window };
        }
        // The slice's range is the volume's, so all slices (and the bar) agree.
        if (!sliceSpec.Range)
        {
          sliceSpec.Range = ColorMapping::dataRange(
            ColorMapping::findArray(image, sliceSpec), sliceSpec.Component, sliceSpec.LogScale);
        }
        vtkDataArray* sliceArray = ColorMapping::findArray(image, sliceSpec);
        if (!slice.Oblique && sliceArray->GetNumberOfComponents() == 1)
        {
          // Axis slices of volumes: VTK's image slice (vtkImageResliceMapper), fast to drag.
          ColorMapping m = ColorMapping::make(image, sliceSpec);
          vtkSmartPointer<vtkImageSlice> imageSlice =
            slice.imageSlice(image, sliceSpec.Array, m.Table);
          imageSlice->SetUserMatrix(matrix);
          renderer->AddViewProp(imageSlice);
          outcome.Props.push_back(imageSlice);
          ++outcome.Slices;
          used = m;
          continue;
        }
        // Oblique slices and components of vectors: the cut polygons, coloured by the mapper.
        vtkSmartPointer<vtkPolyData> cut = slice.cut(image);
        vtkNew<vtkPolyDataMapper> sliceMapper;
        sliceMapper->SetInputData(cut);
        ColorMapping m = ColorMapping::apply(sliceMapper, cut, sliceSpec);
        auto sliceActor = vtkSmartPointer<vtkActor>::New();
        sliceActor->SetMapper(sliceMapper);
        sliceActor->SetUserMatrix(matrix);
        sliceActor->GetProperty()->LightingOff();
        renderer->AddActor(sliceActor);
        outcome.Props.push_back(sliceActor);
        ++outcome.Slices;
        used = m;
      }
    }
  }
  if (spec && !this->needsData())
  {
    bool cell = false;
    try
    {
      ColorMapping::findArray(surface, *spec, &cell);
    }
    catch (const Error& e)
    {
      outcome.Skipped = e.reason();
      return outcome;
    }
    used = ColorMapping::apply(mapper, surface, *spec);
    if (this->Transfer)
    {
      // A custom colour map: the edited transfer function instead of the preset's colours.
      fillFromTransfer(used->Table, *this->Transfer);
    }
    outcome.Colored = true;
  }
  else if (spec && outcome.Slices > 0)
  {
    outcome.Colored = true;
  }
  if (used && addScalarBar && this->ScalarBar)
  {
    vtkSmartPointer<vtkScalarBarActor> bar = used->makeScalarBar();
    renderer->AddViewProp(bar);
    outcome.Props.push_back(bar);
  }
  return outcome;
}
} // namespace parallax
