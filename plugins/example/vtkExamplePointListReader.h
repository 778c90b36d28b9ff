// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef vtkExamplePointListReader_h
#define vtkExamplePointListReader_h

#include <vtkPolyDataAlgorithm.h>

#include <string>

/**
 * Reads a point list: one point per line, "x y z" or "x y z value", '#' starts a comment.
 * The output has one vertex per point and, with values, a point array "value" (the active
 * scalars). A malformed line is an error naming the file and the line.
 */
class vtkExamplePointListReader : public vtkPolyDataAlgorithm
{
public:
  static vtkExamplePointListReader* New();
  vtkTypeMacro(vtkExamplePointListReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

protected:
  vtkExamplePointListReader();
  ~vtkExamplePointListReader() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkExamplePointListReader(const vtkExamplePointListReader&) = delete;
  void operator=(const vtkExamplePointListReader&) = delete;

  std::string FileName;
};

#endif
