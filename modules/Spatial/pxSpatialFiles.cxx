// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxSpatialFiles.h"

#include "pxAlgorithmMonitor.h"
#include "pxAtomicFile.h"
#include "pxError.h"

#include <vtkHyperTreeGrid.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLHyperTreeGridWriter.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>
#include <vtkXMLWriter.h>

#include <algorithm>
#include <cctype>

namespace parallax
{
void writeSpatialResult(const std::string& path, vtkDataObject* data)
{
  std::string ext;
  const auto dot = path.find_last_of('.');
  if (dot != std::string::npos && path.find('/', dot) == std::string::npos)
  {
    ext = path.substr(dot);
    std::transform(ext.begin(),
      ext.end(),
      ext.begin(),
      [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  }
  vtkSmartPointer<vtkXMLWriter> writer;
  std::string want;
  if (vtkHyperTreeGrid::SafeDownCast(data))
  {
    writer = vtkSmartPointer<vtkXMLHyperTreeGridWriter>::New();
    want = ".htg";
  }
  else if (vtkUnstructuredGrid::SafeDownCast(data))
  {
    writer = vtkSmartPointer<vtkXMLUnstructuredGridWriter>::New();
    want = ".vtu";
  }
  else if (vtkPolyData::SafeDownCast(data))
  {
    writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
    want = ".vtp";
  }
  else
  {
    throw Error(
      path, std::string("cannot write a ") + (data ? data->GetClassName() : "null object"));
  }
  if (ext != want)
  {
    throw Error(path, "this result is written as " + want + ", not '" + ext + "'");
  }
  writeFileAtomically(path,
    [&](const std::string& temp)
    {
      writer->SetInputDataObject(data);
      writer->SetFileName(temp.c_str());
      writer->SetDataModeToBinary();
      AlgorithmMonitor monitor(writer, nullptr, "write");
      if (writer->Write() != 1 || !monitor.errors().empty())
      {
        throw Error(path, "could not be written: " + monitor.firstError());
      }
    });
}
} // namespace parallax
