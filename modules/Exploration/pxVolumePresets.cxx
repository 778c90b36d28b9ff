// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxVolumePresets.h"

#include "pxError.h"

#include <vtkAutoInit.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkSmartVolumeMapper.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cmath>
#include <sstream>

// The OpenGL ray caster behind vtkSmartVolumeMapper is an object-factory override.
VTK_MODULE_INIT(vtkRenderingVolumeOpenGL2);

namespace parallax
{
namespace
{
std::vector<TransferFunctionPreset> makePresets()
{
  std::vector<TransferFunctionPreset> all;
  TransferFunctionPreset bone;
  bone.Name = "ct-bone";
  bone.Colors = { { -3024, 0, 0, 0 },
    { -16.4458, 0.729412, 0.254902, 0.301961 },
    { 641.385, 0.905882, 0.815686, 0.552941 },
    { 3071, 1, 1, 1 } };
  bone.Opacities = { { -3024, 0 }, { -16.4458, 0 }, { 641.385, 0.715686 }, { 3071, 0.705882 } };
  all.push_back(bone);

  TransferFunctionPreset soft;
  soft.Name = "ct-soft-tissue";
  soft.Colors = { { -1024, 0, 0, 0 },
    { -160, 0.55, 0.25, 0.15 },
    { 40, 0.88, 0.60, 0.50 },
    { 240, 1.0, 0.94, 0.87 },
    { 3071, 1, 1, 1 } };
  soft.Opacities = { { -1024, 0 }, { -160, 0 }, { 40, 0.15 }, { 240, 0.4 }, { 3071, 0.5 } };
  all.push_back(soft);

  TransferFunctionPreset mr;
  mr.Name = "mr";
  mr.Relative = true;
  mr.Colors = {
    { 0.0, 0, 0, 0 }, { 0.1, 0.3, 0.18, 0.12 }, { 0.4, 0.78, 0.6, 0.5 }, { 1.0, 1, 1, 1 }
  };
  mr.Opacities = { { 0.0, 0 }, { 0.1, 0 }, { 0.4, 0.25 }, { 1.0, 0.8 } };
  all.push_back(mr);
  return all;
}

const std::vector<TransferFunctionPreset>& presets()
{
  static const std::vector<TransferFunctionPreset> all = makePresets();
  return all;
}
} // namespace

std::vector<std::string> TransferFunctionPreset::names()
{
  std::vector<std::string> out;
  for (const auto& p : presets())
  {
    out.push_back(p.Name);
  }
  return out;
}

const TransferFunctionPreset& TransferFunctionPreset::preset(const std::string& name)
{
  for (const auto& p : presets())
  {
    if (p.Name == name)
    {
      return p;
    }
  }
  std::ostringstream known;
  for (const auto& p : presets())
  {
    known << (known.tellp() > 0 ? ", " : "") << p.Name;
  }
  throw Error(
    "--volume", "unknown transfer function preset '" + name + "' (known: " + known.str() + ")");
}

const TransferFunctionPreset& TransferFunctionPreset::guess(const std::array<double, 2>& range)
{
  return preset(range[0] < -500.0 ? "ct-bone" : "mr");
}

vtkSmartPointer<vtkVolumeProperty> TransferFunctionPreset::makeProperty(
  const std::array<double, 2>& range) const
{
  const double lo = range[0];
  const double span = range[1] > range[0] ? range[1] - range[0] : 1.0;
  auto at = [&](double x) { return this->Relative ? lo + x * span : x; };
  vtkNew<vtkColorTransferFunction> colour;
  for (const auto& c : this->Colors)
  {
    colour->AddRGBPoint(at(c[0]), c[1], c[2], c[3]);
  }
  vtkNew<vtkPiecewiseFunction> opacity;
  for (const auto& o : this->Opacities)
  {
    opacity->AddPoint(at(o[0]), o[1]);
  }
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetColor(colour);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
  property->ShadeOn();
  property->SetAmbient(0.3);
  property->SetDiffuse(0.7);
  property->SetSpecular(0.2);
  return property;
}

vtkSmartPointer<vtkVolume> TransferFunctionPreset::makeVolume(vtkImageData* image,
  const std::string& presetName)
{
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  if (!scalars)
  {
    throw Error("--volume", "the image has no point scalars to render as a volume");
  }
  double r[2];
  scalars->GetRange(r, 0);
  const std::array<double, 2> range{ r[0], r[1] };
  const TransferFunctionPreset& preset = presetName.empty() || presetName == "auto"
                                           ? guess(range)
                                           : TransferFunctionPreset::preset(presetName);
  return preset.makeVolume(image);
}

vtkSmartPointer<vtkVolume> TransferFunctionPreset::makeVolume(vtkImageData* image) const
{
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  if (!scalars)
  {
    throw Error("--volume", "the image has no point scalars to render as a volume");
  }
  double r[2];
  scalars->GetRange(r, 0);
  vtkNew<vtkSmartVolumeMapper> mapper;
  mapper->SetInputData(image);
  mapper->SetRequestedRenderModeToDefault();
  auto volume = vtkSmartPointer<vtkVolume>::New();
  volume->SetMapper(mapper);
  volume->SetProperty(this->makeProperty({ r[0], r[1] }));
  return volume;
}

TransferFunctionPreset TransferFunctionPreset::absolute(const std::array<double, 2>& range) const
{
  TransferFunctionPreset out = *this;
  if (this->Relative)
  {
    const double span = range[1] > range[0] ? range[1] - range[0] : 1.0;
    for (auto& c : out.Colors)
    {
      c[0] = range[0] + c[0] * span;
    }
    for (auto& o : out.Opacities)
    {
      o[0] = range[0] + o[0] * span;
    }
    out.Relative = false;
  }
  std::stable_sort(
    out.Colors.begin(), out.Colors.end(), [](const auto& a, const auto& b) { return a[0] < b[0]; });
  std::stable_sort(out.Opacities.begin(),
    out.Opacities.end(),
    [](const auto& a, const auto& b) { return a[0] < b[0]; });
  return out;
}

void TransferFunctionPreset::validate(const std::string& where) const
{
  if (this->Colors.empty() || this->Opacities.empty())
  {
    throw Error(where, "a transfer function needs at least one colour and one opacity point");
  }
  for (std::size_t i = 0; i < this->Colors.size(); ++i)
  {
    const auto& c = this->Colors[i];
    for (int k = 0; k < 4; ++k)
    {
      if (!std::isfinite(c[k]) || (k > 0 && (c[k] < 0.0 || c[k] > 1.0)))
      {
        throw Error(where,
          "colour point " + std::to_string(i) +
            " must be a finite value and r, g, b between 0 and 1");
      }
    }
  }
  for (std::size_t i = 0; i < this->Opacities.size(); ++i)
  {
    const auto& o = this->Opacities[i];
    if (!std::isfinite(o[0]) || !std::isfinite(o[1]) || o[1] < 0.0 || o[1] > 1.0)
    {
      throw Error(where,
        "opacity point " + std::to_string(i) + " must be a finite value and an opacity 0..1");
    }
  }
}
} // namespace parallax
