// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkPxRegistryFilter.h"

#include "pxError.h"
#include "pxFilterRegistry.h"

#include <nlohmann/json.hpp>
#include <vtkDataObject.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkSmartPointer.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkTrivialProducer.h>

vtkStandardNewMacro(vtkPxRegistryFilter);

struct vtkPxRegistryFilter::Internals
{
  parallax::FilterParameters Parameters;
};

vtkPxRegistryFilter::vtkPxRegistryFilter()
  : Internal(new Internals)
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
}

vtkPxRegistryFilter::~vtkPxRegistryFilter()
{
  delete this->Internal;
}

void vtkPxRegistryFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FilterName: " << this->FilterName << "\n";
  os << indent << "Parameters: " << this->GetParametersJSON() << "\n";
}

int vtkPxRegistryFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  return 1;
}

int vtkPxRegistryFilter::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkDataObject");
  return 1;
}

void vtkPxRegistryFilter::SetParameter(const char* name, double value)
{
  this->Internal->Parameters.Numbers[name] = { value };
  this->Modified();
}

void vtkPxRegistryFilter::SetParameter(const char* name, double x, double y, double z)
{
  this->Internal->Parameters.Numbers[name] = { x, y, z };
  this->Modified();
}

void vtkPxRegistryFilter::SetTextParameter(const char* name, const char* value)
{
  this->Internal->Parameters.Strings[name] = value ? value : "";
  this->Modified();
}

void vtkPxRegistryFilter::ClearParameters()
{
  this->Internal->Parameters = {};
  this->Modified();
}

void vtkPxRegistryFilter::SetParametersJSON(const char* text)
{
  parallax::FilterParameters p;
  try
  {
    const nlohmann::json j = nlohmann::json::parse(text ? text : "{}");
    if (!j.is_object())
    {
      vtkErrorMacro(<< "parameters must be a JSON object");
      return;
    }
    for (auto it = j.begin(); it != j.end(); ++it)
    {
      if (it->is_string())
      {
        p.Strings[it.key()] = it->get<std::string>();
      }
      else if (it->is_boolean())
      {
        p.Numbers[it.key()] = { it->get<bool>() ? 1.0 : 0.0 };
      }
      else if (it->is_number())
      {
        p.Numbers[it.key()] = { it->get<double>() };
      }
      else if (it->is_array())
      {
        p.Numbers[it.key()] = it->get<std::vector<double>>();
      }
      else
      {
        vtkErrorMacro(<< "parameter '" << it.key() << "' must be a number, list or text");
        return;
      }
    }
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "parameters are not valid JSON: " << e.what());
    return;
  }
  this->Internal->Parameters = p;
  this->Modified();
}

std::string vtkPxRegistryFilter::GetParametersJSON() const
{
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, v] : this->Internal->Parameters.Numbers)
  {
    j[k] = v.size() == 1 ? nlohmann::json(v[0]) : nlohmann::json(v);
  }
  for (const auto& [k, v] : this->Internal->Parameters.Strings)
  {
    j[k] = v;
  }
  return j.dump();
}

std::string vtkPxRegistryFilter::Validate() const
{
  return parallax::FilterRegistry::instance().validate(
    this->FilterName, this->Internal->Parameters);
}

vtkTypeBool vtkPxRegistryFilter::ProcessRequest(vtkInformation* request,
  vtkInformationVector** inputs,
  vtkInformationVector* outputs)
{
  const parallax::FilterRegistry& registry = parallax::FilterRegistry::instance();
  vtkInformation* outInfo = outputs->GetInformationObject(0);
  vtkInformation* inInfo = inputs[0]->GetInformationObject(0);
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA_OBJECT()))
  {
    const std::string problem = this->Validate();
    vtkDataObject* input = inInfo ? vtkDataObject::GetData(inInfo) : nullptr;
    if (!problem.empty() || !input)
    {
      if (!problem.empty())
      {
        vtkErrorMacro(<< problem);
      }
      return 0;
    }
    // The filter's output type for this input type, without running it: the configured
    // algorithm on an empty input of the same type.
    const parallax::FilterEntry* entry = registry.find(this->FilterName);
    vtkSmartPointer<vtkAlgorithm> algorithm =
      entry->Create(registry.complete(this->FilterName, this->Internal->Parameters));
    vtkSmartPointer<vtkDataObject> empty;
    empty.TakeReference(input->NewInstance());
    vtkNew<vtkTrivialProducer> producer;
    producer->SetOutput(empty);
    algorithm->SetInputConnection(0, producer->GetOutputPort());
    algorithm->UpdateDataObject();
    vtkDataObject* typed = algorithm->GetOutputDataObject(0);
    if (!typed)
    {
      vtkErrorMacro(<< "filter " << this->FilterName << " has no output");
      return 0;
    }
    vtkDataObject* output = vtkDataObject::GetData(outInfo);
    if (!output || !output->IsA(typed->GetClassName()))
    {
      vtkSmartPointer<vtkDataObject> fresh;
      fresh.TakeReference(typed->NewInstance());
      outInfo->Set(vtkDataObject::DATA_OBJECT(), fresh);
    }
    return 1;
  }
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    vtkDataObject* input = vtkDataObject::GetData(inInfo);
    vtkDataObject* output = vtkDataObject::GetData(outInfo);
    try
    {
      vtkSmartPointer<vtkDataObject> result =
        registry.apply(this->FilterName, this->Internal->Parameters, input);
      output->ShallowCopy(result);
    }
    catch (const std::exception& e)
    {
      vtkErrorMacro(<< e.what());
      return 0;
    }
    return 1;
  }
  return this->Superclass::ProcessRequest(request, inputs, outputs);
}
