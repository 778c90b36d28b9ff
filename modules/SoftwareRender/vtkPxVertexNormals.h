// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef vtkPxVertexNormals_h
#define vtkPxVertexNormals_h

#include "ParallaxSoftwareRenderModule.h"

#include <vtkPolyDataAlgorithm.h>

/**
 * VTK algorithm around parallax::VertexNormals (OpenMesh): vertex normals averaged from the
 * adjacent faces, unweighted (0), area-weighted (1) or angle-weighted (2), split at edges
 * sharper than FeatureAngle degrees. The FilterRegistry's "vertex-normals" is this filter.
 */
class PARALLAXSOFTWARERENDER_EXPORT vtkPxVertexNormals : public vtkPolyDataAlgorithm
{
public:
  static vtkPxVertexNormals* New();
  vtkTypeMacro(vtkPxVertexNormals, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** 0 unweighted, 1 area, 2 angle (default). */
  vtkSetClampMacro(Weighting, int, 0, 2);
  vtkGetMacro(Weighting, int);
  /** Degrees; 180 = no splitting (default 30). */
  vtkSetClampMacro(FeatureAngle, double, 0.0, 180.0);
  vtkGetMacro(FeatureAngle, double);

protected:
  vtkPxVertexNormals() = default;
  ~vtkPxVertexNormals() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkPxVertexNormals(const vtkPxVertexNormals&) = delete;
  void operator=(const vtkPxVertexNormals&) = delete;

  int Weighting = 2;
  double FeatureAngle = 30.0;
};

#endif
