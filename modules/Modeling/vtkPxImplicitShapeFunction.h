// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class vtkPxImplicitShapeFunction
 * @brief A parallax::ImplicitShape as a vtkImplicitFunction (negative inside).
 *
 * Lets VTK's own implicit-function consumers (vtkSampleFunction, vtkClipPolyData,
 * vtkExtractGeometry, vtkCutter) use the functional shapes of Parallax::Modeling. The gradient
 * is the central difference of the shape with step GradientStep.
 */
#ifndef vtkPxImplicitShapeFunction_h
#define vtkPxImplicitShapeFunction_h

#include "ParallaxModelingModule.h"
#include "pxImplicitShape.h"
#include "vtkImplicitFunction.h"

#include <memory>

class PARALLAXMODELING_EXPORT vtkPxImplicitShapeFunction : public vtkImplicitFunction
{
public:
  static vtkPxImplicitShapeFunction* New();
  vtkTypeMacro(vtkPxImplicitShapeFunction, vtkImplicitFunction);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The shape (default: the unit sphere at the origin). */
  void SetShape(const parallax::ImplicitShape& shape);
  const parallax::ImplicitShape& GetShape() const { return *this->Shape; }

  vtkSetMacro(GradientStep, double);
  vtkGetMacro(GradientStep, double);

  using vtkImplicitFunction::EvaluateFunction;
  double EvaluateFunction(double x[3]) override;
  void EvaluateGradient(double x[3], double g[3]) override;

protected:
  vtkPxImplicitShapeFunction();
  ~vtkPxImplicitShapeFunction() override;

private:
  vtkPxImplicitShapeFunction(const vtkPxImplicitShapeFunction&) = delete;
  void operator=(const vtkPxImplicitShapeFunction&) = delete;

  std::unique_ptr<parallax::ImplicitShape> Shape;
  double GradientStep = 1e-6;
};

#endif
