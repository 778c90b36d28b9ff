// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef vtkPxBvhReader_h
#define vtkPxBvhReader_h

#include "ParallaxMocapModule.h"

#include <vtkPolyDataAlgorithm.h>

#include <memory>

/**
 * Time-aware BVH reader: the skeleton of the frame at the requested time as a vtkPolyData
 * with one point per joint (End Sites included; positions by forward kinematics, see
 * parallax::BvhFile) and one line per parent-child bone. Point data "Joint" (names) and
 * "EndSite" (0/1); field data "Frame" (1-based) and "Time". TIME_STEPS are f * Frame Time.
 * Without a requested time it gives frame 1.
 */
class PARALLAXMOCAP_EXPORT vtkPxBvhReader : public vtkPolyDataAlgorithm
{
public:
  static vtkPxBvhReader* New();
  vtkTypeMacro(vtkPxBvhReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  vtkIdType GetNumberOfFrames() const;
  vtkIdType GetNumberOfJoints() const;

protected:
  vtkPxBvhReader();
  ~vtkPxBvhReader() override;
  int RequestInformation(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  char* FileName = nullptr;

private:
  vtkPxBvhReader(const vtkPxBvhReader&) = delete;
  void operator=(const vtkPxBvhReader&) = delete;
  bool Load();

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
