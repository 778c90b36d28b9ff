// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class vtkPxBooleanFilter
 * @brief Union, intersection or difference of two closed surface meshes (CGAL corefinement).
 *
 * Input port 0 is the first solid, port 1 the second; the output is their union,
 * intersection or first-minus-second as a closed, outward-oriented triangle mesh (points and
 * triangles only; attributes are not carried over). The work is parallax::booleanOperation:
 * exact predicates, inputs checked for being closed, manifold and free of degenerate and
 * self-intersecting triangles. A bad input makes the filter report a VTK error (the text
 * names the input and the problem, also in GetLastError()) and produce an empty output.
 *
 * Unlike vtkBooleanOperationPolyDataFilter the result is always watertight and shares the
 * points along the intersection curve.
 */
#ifndef vtkPxBooleanFilter_h
#define vtkPxBooleanFilter_h

#include "ParallaxModelingModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class PARALLAXMODELING_EXPORT vtkPxBooleanFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkPxBooleanFilter* New();
  vtkTypeMacro(vtkPxBooleanFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum OperationType
  {
    UNION = 0,
    INTERSECTION = 1,
    DIFFERENCE = 2
  };

  ///@{
  /** The operation (default UNION). */
  vtkSetClampMacro(Operation, int, UNION, DIFFERENCE);
  vtkGetMacro(Operation, int);
  void SetOperationToUnion() { this->SetOperation(UNION); }
  void SetOperationToIntersection() { this->SetOperation(INTERSECTION); }
  void SetOperationToDifference() { this->SetOperation(DIFFERENCE); }
  ///@}

  ///@{
  /**
   * Check each whole input for self-intersections first (default on). Off: only the
   * triangles where the two inputs meet are checked, which is faster.
   */
  vtkSetMacro(CheckSelfIntersections, bool);
  vtkGetMacro(CheckSelfIntersections, bool);
  vtkBooleanMacro(CheckSelfIntersections, bool);
  ///@}

  ///@{
  /**
   * Exact intersection points (CGAL Epeck, default on) rounded to doubles at the end; off:
   * double-precision constructions (Epick), faster, less robust on nearly degenerate input.
   */
  vtkSetMacro(ExactConstructions, bool);
  vtkGetMacro(ExactConstructions, bool);
  vtkBooleanMacro(ExactConstructions, bool);
  ///@}

  /** Convenience: SetInputConnection(1, port). */
  void SetSourceConnection(vtkAlgorithmOutput* port) { this->SetInputConnection(1, port); }

  /** After an update: the volume of the result, whether it is closed, the last error. */
  vtkGetMacro(ResultVolume, double);
  vtkGetMacro(ResultClosed, bool);
  const std::string& GetLastError() const { return this->LastError; }

protected:
  vtkPxBooleanFilter();
  ~vtkPxBooleanFilter() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkPxBooleanFilter(const vtkPxBooleanFilter&) = delete;
  void operator=(const vtkPxBooleanFilter&) = delete;

  int Operation = UNION;
  bool CheckSelfIntersections = true;
  bool ExactConstructions = true;
  double ResultVolume = 0.0;
  bool ResultClosed = false;
  std::string LastError;
};

#endif
