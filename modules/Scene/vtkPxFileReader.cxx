// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkPxFileReader.h"

#include "pxError.h"
#include "pxReaderRegistry.h"

#include <vtkDataObject.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkStreamingDemandDrivenPipeline.h>

vtkStandardNewMacro(vtkPxFileReader);

vtkPxFileReader::vtkPxFileReader()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(1);
}

vtkPxFileReader::~vtkPxFileReader() = default;

void vtkPxFileReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "Format: " << this->Format << "\n";
}

int vtkPxFileReader::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkDataObject");
  return 1;
}

vtkTypeBool vtkPxFileReader::ProcessRequest(vtkInformation* request,
  vtkInformationVector** inputs,
  vtkInformationVector* outputs)
{
  vtkInformation* outInfo = outputs->GetInformationObject(0);
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA_OBJECT()))
  {
    // The output's type is the file's: read it now (once per file name and modification).
    if (!this->Data || this->ReadName != this->FileName || this->ReadTime < this->GetMTime())
    {
      this->ReadName = this->FileName;
      this->ReadTime = this->GetMTime();
      this->Error.clear();
      this->Format.clear();
      try
      {
        const parallax::ReaderRegistry& registry = parallax::ReaderRegistry::instance();
        if (const parallax::ReaderEntry* entry = registry.find(this->FileName))
        {
          this->Format = entry->Name;
        }
        this->Data = registry.read(this->FileName);
      }
      catch (const std::exception& e)
      {
        this->Error = e.what();
        this->Data = vtkSmartPointer<vtkPolyData>::New();
        vtkErrorMacro(<< this->Error);
      }
    }
    vtkDataObject* output = vtkDataObject::GetData(outInfo);
    if (!output || !output->IsA(this->Data->GetClassName()))
    {
      vtkSmartPointer<vtkDataObject> fresh;
      fresh.TakeReference(this->Data->NewInstance());
      outInfo->Set(vtkDataObject::DATA_OBJECT(), fresh);
    }
    return 1;
  }
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    vtkDataObject* output = vtkDataObject::GetData(outInfo);
    if (output && this->Data)
    {
      output->ShallowCopy(this->Data);
    }
    return this->Error.empty() ? 1 : 0;
  }
  return this->Superclass::ProcessRequest(request, inputs, outputs);
}
