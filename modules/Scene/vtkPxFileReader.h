// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef vtkPxFileReader_h
#define vtkPxFileReader_h

#include "ParallaxSceneModule.h"

#include <vtkAlgorithm.h>
#include <vtkSmartPointer.h>

#include <string>

class vtkDataObject;

/**
 * Reads any file format Parallax knows (parallax::ReaderRegistry: VTK's formats, OpenMesh,
 * PCL, and those of modules and plugins), as one VTK algorithm: the pipeline entry point for
 * Python scripts and other front ends. The output type is that of the file (the file is read
 * when the pipeline asks for its data object). Errors name the file and the reason (an
 * ErrorEvent with parallax::Error's text; the output is then empty).
 */
class PARALLAXSCENE_EXPORT vtkPxFileReader : public vtkAlgorithm
{
public:
  static vtkPxFileReader* New();
  vtkTypeMacro(vtkPxFileReader, vtkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  /** The format name the registry chose for the file ("" before reading). */
  const char* GetFormatName() const { return this->Format.c_str(); }
  /** The last error ("" if the last read worked). */
  const char* GetLastError() const { return this->Error.c_str(); }

  vtkDataObject* GetOutput() { return this->GetOutputDataObject(0); }

  vtkTypeBool ProcessRequest(vtkInformation* request,
    vtkInformationVector** inputs,
    vtkInformationVector* outputs) override;

protected:
  vtkPxFileReader();
  ~vtkPxFileReader() override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;

private:
  vtkPxFileReader(const vtkPxFileReader&) = delete;
  void operator=(const vtkPxFileReader&) = delete;

  std::string FileName;
  std::string Format;
  std::string Error;
  std::string ReadName;
  vtkMTimeType ReadTime = 0;
  vtkSmartPointer<vtkDataObject> Data;
};

#endif
