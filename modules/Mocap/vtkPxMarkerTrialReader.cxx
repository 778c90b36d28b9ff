// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkPxMarkerTrialReader.h"

#include "pxBvhFile.h"
#include "pxC3DFile.h"
#include "pxError.h"
#include "pxMarkerCsv.h"
#include "pxMarkerTrial.h"
#include "pxTrcFile.h"

#include <vtkCellArray.h>
#include <vtkDemandDrivenPipeline.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

namespace
{
/** A named array of n tuples with the given number of components (values unset). */
template<typename Array>
vtkSmartPointer<Array> namedArray(const char* name, std::size_t n, int components = 1)
{
  auto array = vtkSmartPointer<Array>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(static_cast<vtkIdType>(n));
  return array;
}
} // namespace

vtkStandardNewMacro(vtkPxMarkerTrialReader);

struct vtkPxMarkerTrialReader::Internals
{
  std::string Loaded;
  parallax::C3DFile File; // markers in File.Points for every format
  std::vector<double> Times;
  vtkSmartPointer<vtkTable> Trajectories;
  vtkSmartPointer<vtkTable> Analog;
  vtkSmartPointer<vtkTable> Rotations;
  std::string Error;
};

vtkPxMarkerTrialReader::vtkPxMarkerTrialReader()
  : Internal(new Internals)
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(5);
}

vtkPxMarkerTrialReader::~vtkPxMarkerTrialReader()
{
  this->SetFileName(nullptr);
}

void vtkPxMarkerTrialReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Frames: " << this->GetNumberOfFrames() << "\n";
  os << indent << "ReadTables: " << this->ReadTables << "\n";
  os << indent << "Markers: " << this->GetNumberOfMarkers() << "\n";
}

vtkTable* vtkPxMarkerTrialReader::GetTrajectoriesOutput()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(1));
}

vtkTable* vtkPxMarkerTrialReader::GetAnalogOutput()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(2));
}

vtkPolyData* vtkPxMarkerTrialReader::GetRotationsOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(3));
}

vtkTable* vtkPxMarkerTrialReader::GetRotationTrajectoriesOutput()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(4));
}

const parallax::C3DFile& vtkPxMarkerTrialReader::GetFile() const
{
  return this->Internal->File;
}

const std::string& vtkPxMarkerTrialReader::GetLastError() const
{
  return this->Internal->Error;
}

vtkIdType vtkPxMarkerTrialReader::GetNumberOfFrames() const
{
  return static_cast<vtkIdType>(this->Internal->File.Points.Frames);
}

vtkIdType vtkPxMarkerTrialReader::GetNumberOfMarkers() const
{
  return static_cast<vtkIdType>(this->Internal->File.Points.markerCount());
}

const std::vector<std::string>& vtkPxMarkerTrialReader::GetWarnings() const
{
  return this->Internal->File.Warnings;
}

int vtkPxMarkerTrialReader::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 || port == 3 ? "vtkPolyData" : "vtkTable");
  return 1;
}

bool vtkPxMarkerTrialReader::Load()
{
  if (!this->FileName || !*this->FileName)
  {
    this->Internal->Error = "no FileName set";
    vtkErrorMacro("no FileName set");
    return false;
  }
  const std::string path = this->FileName;
  if (this->Internal->Loaded == path)
  {
    return true;
  }
  this->Internal->Loaded.clear();
  this->Internal->Error.clear();
  std::string ext = path.substr(std::min(path.size(), path.find_last_of('.')));
  std::transform(ext.begin(),
    ext.end(),
    ext.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  try
  {
    parallax::C3DFile file;
    if (ext == ".c3d")
    {
      file = parallax::readC3D(path);
    }
    else
    {
      file.Points = parallax::readMarkerTrial(path, &file.Warnings);
    }
    this->Internal->File = std::move(file);
  }
  catch (const std::exception& e)
  {
    this->Internal->File = parallax::C3DFile();
    this->Internal->Error = e.what();
    vtkErrorMacro(<< e.what());
    return false;
  }
  const parallax::MarkerTrial& trial = this->Internal->File.Points;
  this->Internal->Times.resize(trial.Frames);
  for (std::size_t f = 0; f < trial.Frames; ++f)
  {
    this->Internal->Times[f] = trial.Rate > 0.0 ? trial.time(f) : static_cast<double>(f);
  }
  this->Internal->Loaded = path;
  this->Internal->Trajectories = nullptr;
  this->Internal->Analog = nullptr;
  this->Internal->Rotations = nullptr;
  return true;
}

int vtkPxMarkerTrialReader::RequestInformation(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  if (!this->Load())
  {
    return 0;
  }
  const auto& times = this->Internal->Times;
  for (int port = 0; port < 5; ++port)
  {
    vtkInformation* info = outputVector->GetInformationObject(port);
    if ((port == 0 || port == 3) && !times.empty())
    {
      info->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(),
        times.data(),
        static_cast<int>(times.size()));
      const double range[2] = { times.front(), times.back() };
      info->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
    }
    else
    {
      info->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
      info->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
    }
  }
  return 1;
}

int vtkPxMarkerTrialReader::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  if (!this->Load())
  {
    return 0;
  }
  const parallax::C3DFile& file = this->Internal->File;
  const parallax::MarkerTrial& trial = file.Points;
  const std::size_t markers = trial.markerCount();
  const auto& times = this->Internal->Times;

  // Port 0: the markers of one frame.
  std::size_t frame = 0;
  {
    vtkInformation* info = outputVector->GetInformationObject(0);
    vtkPolyData* out = vtkPolyData::GetData(info);
    if (info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()) && !times.empty())
    {
      const double t = info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
      const double tolerance = trial.Rate > 0.0 ? 1e-6 / trial.Rate : 1e-6;
      const auto it = std::upper_bound(times.begin(), times.end(), t + tolerance);
      frame = it == times.begin() ? 0 : static_cast<std::size_t>(it - times.begin() - 1);
    }
    else
    {
      for (std::size_t f = 0; f < trial.Frames; ++f)
      {
        bool any = false;
        for (std::size_t m = 0; m < markers && !any; ++m)
        {
          any = trial.valid(f, m);
        }
        if (any)
        {
          frame = f;
          break;
        }
      }
    }
    vtkNew<vtkPoints> points;
    points->SetDataTypeToFloat();
    points->SetNumberOfPoints(static_cast<vtkIdType>(markers));
    vtkNew<vtkCellArray> verts;
    auto labels = namedArray<vtkStringArray>("Label", markers);
    auto valid = namedArray<vtkUnsignedCharArray>("Valid", markers);
    auto residual = namedArray<vtkFloatArray>("Residual", markers);
    for (std::size_t m = 0; m < markers; ++m)
    {
      const auto id = static_cast<vtkIdType>(m);
      const bool ok = frame < trial.Frames && trial.valid(frame, m);
      if (frame < trial.Frames)
      {
        const float* p = trial.position(frame, m);
        points->SetPoint(id, p[0], p[1], p[2]);
      }
      labels->SetValue(id, trial.Labels[m]);
      valid->SetValue(id, ok ? 1 : 0);
      residual->SetValue(id,
        trial.Residuals.empty() || frame >= trial.Frames ? (ok ? 0.0f : -1.0f)
                                                         : trial.Residuals[frame * markers + m]);
      if (ok)
      {
        verts->InsertNextCell(1, &id);
      }
    }
    out->SetPoints(points);
    out->SetVerts(verts);
    out->GetPointData()->AddArray(labels);
    out->GetPointData()->AddArray(valid);
    out->GetPointData()->AddArray(residual);
    vtkNew<vtkDoubleArray> frameNumber;
    frameNumber->SetName("Frame");
    frameNumber->InsertNextValue(
      static_cast<double>(trial.FirstFrame) + static_cast<double>(frame));
    vtkNew<vtkDoubleArray> time;
    time->SetName("Time");
    time->InsertNextValue(frame < times.size() ? times[frame] : 0.0);
    out->GetFieldData()->AddArray(frameNumber);
    out->GetFieldData()->AddArray(time);
    if (frame < times.size())
    {
      out->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), times[frame]);
    }
  }

  // Port 3: the rotations' poses at the same frame.
  {
    vtkPolyData* out = vtkPolyData::GetData(outputVector->GetInformationObject(3));
    const parallax::C3DRotations& rot = file.Rotations;
    const std::size_t count = rot.Matrices.empty() ? 0 : rot.count();
    const std::size_t sample = frame * std::max<std::size_t>(1, rot.Ratio);
    const bool have = sample < rot.Samples;
    vtkNew<vtkPoints> points;
    points->SetDataTypeToFloat();
    points->SetNumberOfPoints(static_cast<vtkIdType>(count));
    vtkNew<vtkCellArray> verts;
    auto labels = namedArray<vtkStringArray>("Label", count);
    auto valid = namedArray<vtkUnsignedCharArray>("Valid", count);
    auto reliability = namedArray<vtkFloatArray>("Reliability", count);
    auto orientation = namedArray<vtkFloatArray>("Orientation", count, 9);
    const vtkSmartPointer<vtkFloatArray> axes[3] = { namedArray<vtkFloatArray>("AxisX", count, 3),
      namedArray<vtkFloatArray>("AxisY", count, 3),
      namedArray<vtkFloatArray>("AxisZ", count, 3) };
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (std::size_t r = 0; r < count; ++r)
    {
      const auto id = static_cast<vtkIdType>(r);
      const bool ok = have && rot.valid(sample, r);
      const float* m = have ? rot.matrix(sample, r) : nullptr;
      auto at = [&](int i, int j) { return ok ? m[4 * i + j] : nan; };
      points->SetPoint(id, at(0, 3), at(1, 3), at(2, 3));
      labels->SetValue(id, rot.Labels[r]);
      valid->SetValue(id, ok ? 1 : 0);
      reliability->SetValue(id, have ? rot.Reliability[sample * rot.count() + r] : -1.0f);
      for (int i = 0; i < 3; ++i)
      {
        for (int j = 0; j < 3; ++j)
        {
          orientation->SetComponent(id, 3 * i + j, at(i, j));
          axes[j]->SetComponent(id, i, at(i, j));
        }
      }
      if (ok)
      {
        verts->InsertNextCell(1, &id);
      }
    }
    out->SetPoints(points);
    out->SetVerts(verts);
    out->GetPointData()->AddArray(labels);
    out->GetPointData()->AddArray(valid);
    out->GetPointData()->AddArray(reliability);
    out->GetPointData()->AddArray(orientation);
    for (const auto& a : axes)
    {
      out->GetPointData()->AddArray(a);
    }
    vtkPolyData* markerOutput = vtkPolyData::GetData(outputVector->GetInformationObject(0));
    out->GetFieldData()->ShallowCopy(markerOutput->GetFieldData());
    if (frame < times.size())
    {
      out->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), times[frame]);
    }
  }

  // Port 1: trajectories (built once per file).
  if (this->ReadTables && !this->Internal->Trajectories)
  {
    vtkNew<vtkTable> table;
    this->Internal->Trajectories = table;
    vtkNew<vtkDoubleArray> frameColumn;
    frameColumn->SetName("Frame");
    vtkNew<vtkDoubleArray> timeColumn;
    timeColumn->SetName("Time");
    frameColumn->SetNumberOfValues(static_cast<vtkIdType>(trial.Frames));
    timeColumn->SetNumberOfValues(static_cast<vtkIdType>(trial.Frames));
    for (std::size_t f = 0; f < trial.Frames; ++f)
    {
      frameColumn->SetValue(
        static_cast<vtkIdType>(f), static_cast<double>(trial.FirstFrame) + static_cast<double>(f));
      timeColumn->SetValue(static_cast<vtkIdType>(f), times[f]);
    }
    table->AddColumn(frameColumn);
    table->AddColumn(timeColumn);
    for (std::size_t m = 0; m < markers; ++m)
    {
      for (int k = 0; k < 3; ++k)
      {
        vtkNew<vtkFloatArray> column;
        column->SetName((trial.Labels[m] + (k == 0 ? "_X" : k == 1 ? "_Y" : "_Z")).c_str());
        column->SetNumberOfValues(static_cast<vtkIdType>(trial.Frames));
        for (std::size_t f = 0; f < trial.Frames; ++f)
        {
          column->SetValue(static_cast<vtkIdType>(f), trial.position(f, m)[k]);
        }
        table->AddColumn(column);
      }
    }
  }

  // Port 2: analog channels (built once per file).
  if (this->ReadTables && !this->Internal->Analog)
  {
    vtkNew<vtkTable> table;
    this->Internal->Analog = table;
    const std::size_t channels = file.analogChannelCount();
    const std::size_t samples = file.analogSampleCount();
    vtkNew<vtkDoubleArray> timeColumn;
    timeColumn->SetName("Time");
    timeColumn->SetNumberOfValues(static_cast<vtkIdType>(samples));
    for (std::size_t s = 0; s < samples; ++s)
    {
      timeColumn->SetValue(static_cast<vtkIdType>(s),
        file.AnalogRate > 0.0 ? static_cast<double>(s) / file.AnalogRate : 0.0);
    }
    table->AddColumn(timeColumn);
    for (std::size_t c = 0; c < channels; ++c)
    {
      vtkNew<vtkFloatArray> column;
      column->SetName(file.AnalogLabels[c].c_str());
      column->SetNumberOfValues(static_cast<vtkIdType>(samples));
      for (std::size_t s = 0; s < samples; ++s)
      {
        column->SetValue(static_cast<vtkIdType>(s), file.Analog[s * channels + c]);
      }
      table->AddColumn(column);
    }
  }
  // Port 4: rotation trajectories (built once per file).
  if (this->ReadTables && !this->Internal->Rotations)
  {
    vtkNew<vtkTable> table;
    this->Internal->Rotations = table;
    const parallax::C3DRotations& rot = file.Rotations;
    const std::size_t count = rot.Matrices.empty() ? 0 : rot.count();
    const std::size_t samples = count ? rot.Samples : 0;
    vtkNew<vtkDoubleArray> sampleColumn;
    sampleColumn->SetName("Sample");
    sampleColumn->SetNumberOfValues(static_cast<vtkIdType>(samples));
    vtkNew<vtkDoubleArray> timeColumn;
    timeColumn->SetName("Time");
    timeColumn->SetNumberOfValues(static_cast<vtkIdType>(samples));
    for (std::size_t k = 0; k < samples; ++k)
    {
      sampleColumn->SetValue(static_cast<vtkIdType>(k), static_cast<double>(k));
      timeColumn->SetValue(static_cast<vtkIdType>(k),
        rot.Rate > 0.0 ? static_cast<double>(k) / rot.Rate : static_cast<double>(k));
    }
    table->AddColumn(sampleColumn);
    table->AddColumn(timeColumn);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (std::size_t r = 0; r < count; ++r)
    {
      // R00..R22 are matrix entries (i, j); PX, PY, PZ the translation column.
      const int entries[12][2] = { { 0, 0 },
        { 0, 1 },
        { 0, 2 },
        { 1, 0 },
        { 1, 1 },
        { 1, 2 },
        { 2, 0 },
        { 2, 1 },
        { 2, 2 },
        { 0, 3 },
        { 1, 3 },
        { 2, 3 } };
      const char* suffixes[12] = {
        "_R00", "_R01", "_R02", "_R10", "_R11", "_R12", "_R20", "_R21", "_R22", "_PX", "_PY", "_PZ"
      };
      for (int e = 0; e < 12; ++e)
      {
        vtkNew<vtkFloatArray> column;
        column->SetName((rot.Labels[r] + suffixes[e]).c_str());
        column->SetNumberOfValues(static_cast<vtkIdType>(samples));
        for (std::size_t k = 0; k < samples; ++k)
        {
          column->SetValue(static_cast<vtkIdType>(k),
            rot.valid(k, r) ? rot.matrix(k, r)[4 * entries[e][0] + entries[e][1]] : nan);
        }
        table->AddColumn(column);
      }
      vtkNew<vtkFloatArray> column;
      column->SetName((rot.Labels[r] + "_Reliability").c_str());
      column->SetNumberOfValues(static_cast<vtkIdType>(samples));
      for (std::size_t k = 0; k < samples; ++k)
      {
        column->SetValue(static_cast<vtkIdType>(k), rot.Reliability[k * rot.count() + r]);
      }
      table->AddColumn(column);
    }
  }
  if (this->ReadTables)
  {
    vtkTable::GetData(outputVector->GetInformationObject(4))
      ->ShallowCopy(this->Internal->Rotations);
    vtkTable::GetData(outputVector->GetInformationObject(1))
      ->ShallowCopy(this->Internal->Trajectories);
    vtkTable::GetData(outputVector->GetInformationObject(2))->ShallowCopy(this->Internal->Analog);
  }
  return 1;
}
