// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class vtkPxPCDReader
 * @brief Reads PCL point clouds (.pcd: ascii, binary, binary_compressed) into vtkPolyData.
 *
 * PCL parses the file into a PCLPointCloud2; the reader copies the x y z points as vertex
 * cells and turns the other fields into point arrays: normal_x/normal_y/normal_z become
 * "Normals", rgb/rgba become "RGB" (unsigned char, 3 components, set as scalars), every
 * other single-valued field becomes a float array of its name. Points with a non-finite
 * coordinate (the NaN padding of organized clouds) are dropped; SkippedPoints reports how
 * many were.
 */
#ifndef vtkPxPCDReader_h
#define vtkPxPCDReader_h

#include "ParallaxIOModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class PARALLAXIO_EXPORT vtkPxPCDReader : public vtkPolyDataAlgorithm
{
public:
  static vtkPxPCDReader* New();
  vtkTypeMacro(vtkPxPCDReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The file to read (default: none). */
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  /** After an update: points dropped for a non-finite coordinate. */
  vtkGetMacro(SkippedPoints, vtkIdType);

protected:
  vtkPxPCDReader();
  ~vtkPxPCDReader() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkPxPCDReader(const vtkPxPCDReader&) = delete;
  void operator=(const vtkPxPCDReader&) = delete;

  std::string FileName;
  vtkIdType SkippedPoints = 0;
};

#endif
