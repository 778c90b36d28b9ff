// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef vtkExampleWaveFilter_h
#define vtkExampleWaveFilter_h

#include <vtkPolyDataAlgorithm.h>

/** Moves every point along z by Amplitude * sin(2 pi x / Wavelength). */
class vtkExampleWaveFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkExampleWaveFilter* New();
  vtkTypeMacro(vtkExampleWaveFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetMacro(Amplitude, double);
  vtkGetMacro(Amplitude, double);
  vtkSetMacro(Wavelength, double);
  vtkGetMacro(Wavelength, double);

protected:
  vtkExampleWaveFilter() = default;
  ~vtkExampleWaveFilter() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkExampleWaveFilter(const vtkExampleWaveFilter&) = delete;
  void operator=(const vtkExampleWaveFilter&) = delete;

  double Amplitude = 0.1;
  double Wavelength = 1.0;
};

#endif
