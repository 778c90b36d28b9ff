// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxPolyDataWriter.h"

#include "pxAtomicFile.h"
#include "pxError.h"

#include <vtkNew.h>
#include <vtkOBJWriter.h>
#include <vtkPLYWriter.h>
#include <vtkPolyData.h>
#include <vtkPolyDataWriter.h>
#include <vtkSTLWriter.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace parallax
{
std::string polyDataWriterExtensions()
{
  return ".vtp, .vtk, .stl, .ply or .obj";
}

void writePolyData(const std::string& path, vtkPolyData* mesh)
{
  if (!mesh)
  {
    throw Error(path, "nothing to write");
  }
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(),
    ext.end(),
    ext.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent))
  {
    throw Error(path, "output folder does not exist");
  }
  if (ext != ".vtp" && ext != ".vtk" && ext != ".stl" && ext != ".ply" && ext != ".obj")
  {
    throw Error(
      path, "unsupported output type '" + ext + "' (use " + polyDataWriterExtensions() + ")");
  }
  writeFileAtomically(path,
    [&](const std::string& temp)
    {
      int ok = 0;
      unsigned long code = 0;
      auto run = [&](auto* writer)
      {
        writer->SetFileName(temp.c_str());
        writer->SetInputData(mesh);
        ok = writer->Write();
        code = writer->GetErrorCode();
      };
      if (ext == ".vtp")
      {
        vtkNew<vtkXMLPolyDataWriter> w;
        w->SetDataModeToAppended();
        run(w.Get());
      }
      else if (ext == ".vtk")
      {
        vtkNew<vtkPolyDataWriter> w;
        w->SetFileTypeToBinary();
        run(w.Get());
      }
      else if (ext == ".stl")
      {
        vtkNew<vtkSTLWriter> w;
        w->SetFileTypeToBinary();
        run(w.Get());
      }
      else if (ext == ".ply")
      {
        vtkNew<vtkPLYWriter> w;
        w->SetFileTypeToBinary();
        run(w.Get());
      }
      else
      {
        vtkNew<vtkOBJWriter> w;
        run(w.Get());
      }
      if (ok != 1 || code != 0)
      {
        throw Error(path, "the VTK writer failed");
      }
    });
}
} // namespace parallax
