// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef vtkPxRegistryFilter_h
#define vtkPxRegistryFilter_h

#include "ParallaxSceneModule.h"

#include <vtkAlgorithm.h>

#include <string>

/**
 * Any filter of parallax::FilterRegistry (built-in or from a plugin) as one VTK algorithm:
 * choose it by name, set its declared properties (SetParameter for numbers and vectors,
 * SetTextParameter for text and choices, or all at once as JSON), and connect it like any VTK
 * filter. Parameters are validated against the declaration; an invalid one is an error naming
 * the property. The output type is the one the filter produces for the input's type.
 */
class PARALLAXSCENE_EXPORT vtkPxRegistryFilter : public vtkAlgorithm
{
public:
  static vtkPxRegistryFilter* New();
  vtkTypeMacro(vtkPxRegistryFilter, vtkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FilterName);
  vtkGetCharFromStdStringMacro(FilterName);

  void SetParameter(const char* name, double value);
  void SetParameter(const char* name, double x, double y, double z);
  void SetTextParameter(const char* name, const char* value);
  /** Replace all parameters: a JSON object such as {"normal": [0, 0, 1], "invert": true}. */
  void SetParametersJSON(const char* json);
  /** The parameters as JSON (what a scene file would hold). */
  std::string GetParametersJSON() const;
  void ClearParameters();
  /** "" if the parameters suit the filter, else why not. */
  std::string Validate() const;

  vtkDataObject* GetOutput() { return this->GetOutputDataObject(0); }
  vtkTypeBool ProcessRequest(vtkInformation* request,
    vtkInformationVector** inputs,
    vtkInformationVector* outputs) override;

protected:
  vtkPxRegistryFilter();
  ~vtkPxRegistryFilter() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;

private:
  vtkPxRegistryFilter(const vtkPxRegistryFilter&) = delete;
  void operator=(const vtkPxRegistryFilter&) = delete;

  struct Internals;
  Internals* Internal;
  std::string FilterName;
};

#endif
