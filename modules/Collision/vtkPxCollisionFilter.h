// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef vtkPxCollisionFilter_h
#define vtkPxCollisionFilter_h

#include "ParallaxCollisionModule.h"
#include "vtkPolyDataAlgorithm.h"

class vtkMatrix4x4;

/**
 * Exact collision of two surfaces (parallax::collide) as a VTK filter.
 *
 * Input 0 (moved by Matrix0) and input 1 (moved by Matrix1; both default to the identity, must
 * be rigid) are polygonal surfaces. Output 0 is input 0 with the cell array "Colliding"
 * (1 for its triangles in an intersecting pair, after triangulating polygons, otherwise 0);
 * output 1 is input 1 likewise; output 2 holds the contact segments as lines in world
 * coordinates. GetCollide(), GetNumberOfPairs() and GetContained() give the answer. Errors
 * (an empty input, NaN coordinates, a non-rigid matrix) are reported with vtkErrorMacro and
 * produce empty outputs.
 */
class PARALLAXCOLLISION_EXPORT vtkPxCollisionFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkPxCollisionFilter* New();
  vtkTypeMacro(vtkPxCollisionFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetMatrix0(vtkMatrix4x4* matrix);
  void SetMatrix1(vtkMatrix4x4* matrix);
  vtkGetObjectMacro(Matrix0, vtkMatrix4x4);
  vtkGetObjectMacro(Matrix1, vtkMatrix4x4);

  /** Compute contact segments for output 2 (default on). */
  vtkSetMacro(ComputeContacts, bool);
  vtkGetMacro(ComputeContacts, bool);

  vtkGetMacro(Collide, bool);
  vtkGetMacro(Contained, bool);
  vtkGetMacro(NumberOfPairs, vtkIdType);

protected:
  vtkPxCollisionFilter();
  ~vtkPxCollisionFilter() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  vtkMTimeType GetMTime() override;

private:
  vtkPxCollisionFilter(const vtkPxCollisionFilter&) = delete;
  void operator=(const vtkPxCollisionFilter&) = delete;

  vtkMatrix4x4* Matrix0 = nullptr;
  vtkMatrix4x4* Matrix1 = nullptr;
  bool ComputeContacts = true;
  bool Collide = false;
  bool Contained = false;
  vtkIdType NumberOfPairs = 0;
};

#endif
