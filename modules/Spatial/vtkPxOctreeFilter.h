// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef vtkPxOctreeFilter_h
#define vtkPxOctreeFilter_h

#include "ParallaxSpatialModule.h"

#include <vtkAlgorithm.h>

#include <string>

class vtkHyperTreeGrid;
class vtkImplicitFunction;
class vtkUnstructuredGrid;

/**
 * The seed's region octree (a quadtree for a one-slice image) of a closed surface
 * (vtkPolyData), of an image or volume with a threshold (vtkImageData; a voxel is inside when
 * its first scalar component is >= Threshold) or of an implicit function (negative inside,
 * with a Lipschitz bound; no input connection, Bounds required).
 *
 * Output port 0 is a vtkHyperTreeGrid with one tree over the domain and the cell field
 * "state" (0 white, 1 black, 2 partial) and "level"; output port 1 (when
 * GenerateLeafBoxes is on) a vtkUnstructuredGrid with one voxel (pixel) per leaf and the same
 * fields. After Update the statistics getters hold leaves per state and the black and partial
 * volumes (areas for a quadtree): the object's volume lies in [black, black + partial].
 *
 * A surface that is not closed, an image without scalars or a missing implicit-function
 * domain fail with a vtkErrorMacro; GetErrorMessage() keeps the reason without VTK's prefix.
 */
class PARALLAXSPATIAL_EXPORT vtkPxOctreeFilter : public vtkAlgorithm
{
public:
  static vtkPxOctreeFilter* New();
  vtkTypeMacro(vtkPxOctreeFilter, vtkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Maximum subdivision level (root = 0); default 6. */
  vtkSetClampMacro(MaxDepth, int, 0, 30);
  vtkGetMacro(MaxDepth, int);

  /** Image input: voxels with value >= Threshold are inside (default 0.5). */
  vtkSetMacro(Threshold, double);
  vtkGetMacro(Threshold, double);

  /** Implicit input (used when set, instead of an input connection). */
  virtual void SetImplicitFunction(vtkImplicitFunction* function);
  vtkGetObjectMacro(ImplicitFunction, vtkImplicitFunction);
  /** Lipschitz bound of the implicit function (1 for signed distances). */
  vtkSetMacro(LipschitzConstant, double);
  vtkGetMacro(LipschitzConstant, double);

  /**
   * Octree domain. Unset (all zero) means the cube around the input's bounds; required for
   * implicit functions. Images always use their voxel grid.
   */
  vtkSetVector6Macro(Bounds, double);
  vtkGetVector6Macro(Bounds, double);

  /** Also produce the leaf boxes on output port 1 (default on). */
  vtkSetMacro(GenerateLeafBoxes, bool);
  vtkGetMacro(GenerateLeafBoxes, bool);
  vtkBooleanMacro(GenerateLeafBoxes, bool);

  /** The surface or image (convenience for SetInputDataObject(0, input)). */
  void SetInputData(vtkDataObject* input) { this->SetInputDataObject(0, input); }

  vtkHyperTreeGrid* GetHyperTreeGridOutput();
  vtkUnstructuredGrid* GetLeafBoxesOutput();

  /** Statistics of the last update. */
  vtkGetMacro(NumberOfWhiteLeaves, vtkIdType);
  vtkGetMacro(NumberOfBlackLeaves, vtkIdType);
  vtkGetMacro(NumberOfPartialLeaves, vtkIdType);
  vtkGetMacro(NumberOfNodes, vtkIdType);
  vtkGetMacro(DepthReached, int);
  vtkGetMacro(Dimension, int);
  /** Black volume (a lower bound of the object's volume). */
  vtkGetMacro(BlackVolume, double);
  /** Partial volume; BlackVolume + PartialVolume is an upper bound. */
  vtkGetMacro(PartialVolume, double);
  /** The reason of the last failure, or "". */
  const std::string& GetErrorMessage() const { return this->ErrorMessage; }

  vtkTypeBool ProcessRequest(vtkInformation* request,
    vtkInformationVector** inInfo,
    vtkInformationVector* outInfo) override;
  vtkMTimeType GetMTime() override;

protected:
  vtkPxOctreeFilter();
  ~vtkPxOctreeFilter() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request,
    vtkInformationVector** inInfo,
    vtkInformationVector* outInfo);

  int MaxDepth = 6;
  double Threshold = 0.5;
  vtkImplicitFunction* ImplicitFunction = nullptr;
  double LipschitzConstant = 1.0;
  double Bounds[6] = { 0, 0, 0, 0, 0, 0 };
  bool GenerateLeafBoxes = true;

  vtkIdType NumberOfWhiteLeaves = 0;
  vtkIdType NumberOfBlackLeaves = 0;
  vtkIdType NumberOfPartialLeaves = 0;
  vtkIdType NumberOfNodes = 0;
  int DepthReached = 0;
  int Dimension = 3;
  double BlackVolume = 0;
  double PartialVolume = 0;
  std::string ErrorMessage;

private:
  vtkPxOctreeFilter(const vtkPxOctreeFilter&) = delete;
  void operator=(const vtkPxOctreeFilter&) = delete;
};

#endif
