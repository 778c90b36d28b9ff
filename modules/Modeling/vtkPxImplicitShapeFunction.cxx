// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkPxImplicitShapeFunction.h"

#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkPxImplicitShapeFunction);

vtkPxImplicitShapeFunction::vtkPxImplicitShapeFunction()
  : Shape(std::make_unique<parallax::ImplicitShape>(
      parallax::ImplicitShape::sphere({ 0.0, 0.0, 0.0 }, 1.0)))
{
}

vtkPxImplicitShapeFunction::~vtkPxImplicitShapeFunction() = default;

void vtkPxImplicitShapeFunction::SetShape(const parallax::ImplicitShape& shape)
{
  *this->Shape = shape;
  this->Modified();
}

double vtkPxImplicitShapeFunction::EvaluateFunction(double x[3])
{
  return this->Shape->value({ x[0], x[1], x[2] });
}

void vtkPxImplicitShapeFunction::EvaluateGradient(double x[3], double g[3])
{
  const parallax::Vec3 grad = this->Shape->gradient({ x[0], x[1], x[2] }, this->GradientStep);
  g[0] = grad[0];
  g[1] = grad[1];
  g[2] = grad[2];
}

void vtkPxImplicitShapeFunction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "GradientStep: " << this->GradientStep << "\n";
}
