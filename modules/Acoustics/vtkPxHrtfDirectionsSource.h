// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class vtkPxHrtfDirectionsSource
 * @brief The measurement directions of a SOFA HRTF file as points, for a 3-D view.
 *
 * Reads FileName with parallax::HrtfSet and outputs one vertex per measured direction at
 * Radius along it, in the head convention of the scene (x right, y up, -z forward, so SOFA
 * azimuth 90 deg = left = -x), with point arrays
 * "azimuth", "elevation" (degrees, SOFA), "itd_ms" (cross-correlation ITD) and "ild_8k_db".
 * Errors (unreadable file) are reported through vtkErrorMacro and leave the output empty;
 * ErrorText() holds the parallax::Error text.
 */
#ifndef vtkPxHrtfDirectionsSource_h
#define vtkPxHrtfDirectionsSource_h

#include "ParallaxAcousticsModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class PARALLAXACOUSTICS_EXPORT vtkPxHrtfDirectionsSource : public vtkPolyDataAlgorithm
{
public:
  static vtkPxHrtfDirectionsSource* New();
  vtkTypeMacro(vtkPxHrtfDirectionsSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  vtkSetMacro(Radius, double);
  vtkGetMacro(Radius, double);
  const std::string& ErrorText() const { return this->LastError; }

protected:
  vtkPxHrtfDirectionsSource();
  ~vtkPxHrtfDirectionsSource() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkPxHrtfDirectionsSource(const vtkPxHrtfDirectionsSource&) = delete;
  void operator=(const vtkPxHrtfDirectionsSource&) = delete;

  std::string FileName;
  double Radius = 1.0;
  std::string LastError;
};

#endif
