// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkPxPVDReader.h"

#include "pxAlgorithmMonitor.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataObject.h>
#include <vtkDataObjectTypes.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkSmartPointer.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLGenericDataObjectReader.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <sstream>

vtkStandardNewMacro(vtkPxPVDReader);

namespace
{
/** The first error a nested reader reports. */
struct FirstError
{
  std::string Text;
  static void onError(vtkObject*, unsigned long, void* self, void* call)
  {
    auto* me = static_cast<FirstError*>(self);
    if (me->Text.empty() && call)
    {
      me->Text = parallax::AlgorithmMonitor::cleanMessage(static_cast<const char*>(call));
    }
  }
};
} // namespace

vtkPxPVDReader::vtkPxPVDReader()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(1);
}

vtkPxPVDReader::~vtkPxPVDReader() = default;

int vtkPxPVDReader::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkDataObject");
  return 1;
}

bool vtkPxPVDReader::ReadCollection()
{
  namespace fs = std::filesystem;
  if (this->FileName.empty())
  {
    vtkErrorMacro("no file name");
    return false;
  }
  std::error_code ec;
  const auto stamp = fs::last_write_time(this->FileName, ec);
  if (!ec && this->ParsedFileName == this->FileName && this->ParsedTime == stamp &&
      !this->Steps.empty() && this->DataType >= 0)
  {
    return true;
  }
  this->Steps.clear();
  this->DataType = -1;
  this->ParsedFileName.clear();
  const std::string& name = this->FileName;
  if (!fs::is_regular_file(name, ec))
  {
    vtkErrorMacro(<< name << ": no such file");
    return false;
  }
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(name.c_str());
  FirstError parseError;
  vtkNew<vtkCallbackCommand> onParseError;
  onParseError->SetCallback(&FirstError::onError);
  onParseError->SetClientData(&parseError);
  parser->AddObserver(vtkCommand::ErrorEvent, onParseError);
  if (!parser->Parse() || !parser->GetRootElement())
  {
    vtkErrorMacro(<< name << ": not readable as XML"
                  << (parseError.Text.empty() ? "" : " (" + parseError.Text + ")"));
    return false;
  }
  vtkXMLDataElement* root = parser->GetRootElement();
  const char* type = root->GetAttribute("type");
  if (std::strcmp(root->GetName(), "VTKFile") != 0 || !type || std::strcmp(type, "Collection"))
  {
    vtkErrorMacro(<< name << ": not a VTK collection (expected <VTKFile type=\"Collection\">)");
    return false;
  }
  vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
  if (!collection)
  {
    vtkErrorMacro(<< name << ": no <Collection> element");
    return false;
  }
  const fs::path folder = fs::path(name).parent_path();
  for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i)
  {
    vtkXMLDataElement* ds = collection->GetNestedElement(i);
    if (std::strcmp(ds->GetName(), "DataSet") != 0)
    {
      continue;
    }
    const char* file = ds->GetAttribute("file");
    if (!file || !*file)
    {
      vtkErrorMacro(<< name << ": DataSet " << i << " has no file attribute");
      return false;
    }
    const char* part = ds->GetAttribute("part");
    if (part && std::strcmp(part, "0") != 0)
    {
      vtkErrorMacro(<< name << ": DataSet '" << file << "' is part " << part
                    << "; collections of several parts are not supported");
      return false;
    }
    double t = static_cast<double>(this->Steps.size());
    if (ds->GetAttribute("timestep") && !ds->GetScalarAttribute("timestep", t))
    {
      vtkErrorMacro(<< name << ": DataSet '" << file << "' has a timestep that is not a number");
      return false;
    }
    fs::path path(file);
    if (path.is_relative())
    {
      path = folder / path;
    }
    this->Steps.emplace_back(t, path.string());
  }
  if (this->Steps.empty())
  {
    vtkErrorMacro(<< name << ": the collection lists no DataSet");
    return false;
  }
  std::stable_sort(this->Steps.begin(),
    this->Steps.end(),
    [](const auto& a, const auto& b) { return a.first < b.first; });
  for (std::size_t i = 1; i < this->Steps.size(); ++i)
  {
    if (this->Steps[i].first == this->Steps[i - 1].first)
    {
      vtkErrorMacro(<< name << ": two data sets for time " << this->Steps[i].first
                    << " (collections of several parts are not supported)");
      return false;
    }
  }
  for (const auto& step : this->Steps)
  {
    if (!fs::is_regular_file(step.second, ec))
    {
      vtkErrorMacro(<< name << ": time step " << step.first << ": no file " << step.second);
      return false;
    }
    vtkNew<vtkXMLGenericDataObjectReader> probe;
    bool parallel = false;
    const int stepType = probe->ReadOutputType(step.second.c_str(), parallel);
    if (stepType < 0)
    {
      vtkErrorMacro(<< name << ": time step " << step.first << ": " << step.second
                    << " is not a VTK XML data file");
      return false;
    }
    if (this->DataType >= 0 && stepType != this->DataType)
    {
      vtkErrorMacro(<< name << ": time step " << step.first << " is a "
                    << vtkDataObjectTypes::GetClassNameFromTypeId(stepType) << ", the first a "
                    << vtkDataObjectTypes::GetClassNameFromTypeId(this->DataType)
                    << " (all steps must have the same type)");
      return false;
    }
    this->DataType = stepType;
  }
  this->ParsedFileName = name;
  this->ParsedTime = stamp;
  return true;
}

int vtkPxPVDReader::RequestDataObject(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  if (!this->ReadCollection())
  {
    return 0;
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkDataObject* output = vtkDataObject::GetData(outInfo);
  if (!output || output->GetDataObjectType() != this->DataType)
  {
    vtkSmartPointer<vtkDataObject> fresh =
      vtkSmartPointer<vtkDataObject>::Take(vtkDataObjectTypes::NewDataObject(this->DataType));
    if (!fresh)
    {
      vtkErrorMacro(<< this->FileName << ": cannot make a data object of type " << this->DataType);
      return 0;
    }
    outInfo->Set(vtkDataObject::DATA_OBJECT(), fresh);
  }
  return 1;
}

int vtkPxPVDReader::RequestInformation(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  if (!this->ReadCollection())
  {
    return 0;
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  std::vector<double> times;
  for (const auto& step : this->Steps)
  {
    times.push_back(step.first);
  }
  outInfo->Set(
    vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(), static_cast<int>(times.size()));
  const double range[2] = { times.front(), times.back() };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  // Structured data (.vti .vts .vtr): the first step's extent is the whole extent.
  if (this->DataType == VTK_IMAGE_DATA || this->DataType == VTK_STRUCTURED_GRID ||
      this->DataType == VTK_RECTILINEAR_GRID)
  {
    vtkNew<vtkXMLGenericDataObjectReader> first;
    first->SetFileName(this->Steps.front().second.c_str());
    first->UpdateInformation();
    vtkInformation* firstInfo = first->GetOutputInformation(0);
    if (firstInfo && firstInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    {
      outInfo->CopyEntry(firstInfo, vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
    }
  }
  return 1;
}

int vtkPxPVDReader::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkDataObject* output = vtkDataObject::GetData(outInfo);
  if (!output || this->Steps.empty())
  {
    vtkErrorMacro(<< this->FileName << ": no output");
    return 0;
  }
  std::size_t index = 0;
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    const double t = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
    while (index + 1 < this->Steps.size() && this->Steps[index + 1].first <= t)
    {
      ++index;
    }
  }
  const auto& [time, file] = this->Steps[index];
  vtkNew<vtkXMLGenericDataObjectReader> reader;
  reader->SetFileName(file.c_str());
  FirstError error;
  vtkNew<vtkCallbackCommand> onError;
  onError->SetCallback(&FirstError::onError);
  onError->SetClientData(&error);
  reader->AddObserver(vtkCommand::ErrorEvent, onError);
  reader->Update();
  vtkDataObject* step = reader->GetOutputDataObject(0);
  if (!error.Text.empty() || !step)
  {
    vtkErrorMacro(<< this->FileName << ": time step " << time << " (" << file
                  << "): " << (error.Text.empty() ? "no output" : error.Text));
    return 0;
  }
  output->ShallowCopy(step);
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), time);
  this->CurrentStep = static_cast<int>(index);
  return 1;
}

void vtkPxPVDReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "TimeSteps: " << this->Steps.size() << "\n";
  os << indent << "CurrentStep: " << this->CurrentStep << "\n";
}
