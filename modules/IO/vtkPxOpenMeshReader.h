// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class vtkPxOpenMeshReader
 * @brief Reads the polygon-mesh formats of OpenMesh (.off, .om) into vtkPolyData.
 *
 * OpenMesh's I/O layer parses the file into a half-edge PolyMesh; this reader copies its
 * vertices and faces (any polygon size) and, where the file has them, the vertex normals
 * ("Normals") and vertex colours ("Colors", unsigned char RGB). A file OpenMesh cannot parse
 * raises an ErrorEvent naming the file, and the output stays empty.
 */
#ifndef vtkPxOpenMeshReader_h
#define vtkPxOpenMeshReader_h

#include "ParallaxIOModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class PARALLAXIO_EXPORT vtkPxOpenMeshReader : public vtkPolyDataAlgorithm
{
public:
  static vtkPxOpenMeshReader* New();
  vtkTypeMacro(vtkPxOpenMeshReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The file to read (default: none). */
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

protected:
  vtkPxOpenMeshReader();
  ~vtkPxOpenMeshReader() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkPxOpenMeshReader(const vtkPxOpenMeshReader&) = delete;
  void operator=(const vtkPxOpenMeshReader&) = delete;

  std::string FileName;
};

#endif
