// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef vtkPxSegmentAxesSource_h
#define vtkPxSegmentAxesSource_h

#include "ParallaxKinematicsModule.h"

#include <vtkPolyDataAlgorithm.h>

#include <array>
#include <string>
#include <vector>

/**
 * Fitted segments drawn as axes: for every pose (y = R x + p) three lines from p along the
 * columns of R, AxisLength long, with unsigned-char RGB cell colours "Colors" (x red,
 * y green, z blue) and a cell array "Segment" (the pose's index). Invalid poses are skipped.
 */
class PARALLAXKINEMATICS_EXPORT vtkPxSegmentAxesSource : public vtkPolyDataAlgorithm
{
public:
  static vtkPxSegmentAxesSource* New();
  vtkTypeMacro(vtkPxSegmentAxesSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Remove all poses. */
  void ClearPoses();
  /** Add one pose (R row-major); returns its index. */
  int AddPose(const std::array<double, 9>& r, const std::array<double, 3>& p, bool valid = true);
  int GetNumberOfPoses() const { return static_cast<int>(this->Poses.size()); }

  vtkSetMacro(AxisLength, double);
  vtkGetMacro(AxisLength, double);

protected:
  vtkPxSegmentAxesSource();
  ~vtkPxSegmentAxesSource() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkPxSegmentAxesSource(const vtkPxSegmentAxesSource&) = delete;
  void operator=(const vtkPxSegmentAxesSource&) = delete;

  struct Pose
  {
    std::array<double, 9> R;
    std::array<double, 3> p;
    bool Valid;
  };
  std::vector<Pose> Poses;
  double AxisLength = 100.0;
};

#endif
