// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class vtkPxPVDReader
 * @brief Reads a ParaView data collection (.pvd) as one time-varying dataset.
 *
 * A .pvd file lists VTK XML files (.vtp .vtu .vti .vts .vtr) with a time each:
 *
 *   <VTKFile type="Collection" version="0.1">
 *     <Collection>
 *       <DataSet timestep="0" part="0" file="wave_000.vtp"/>
 *       <DataSet timestep="0.5" file="wave_001.vtp"/> ...
 *
 * The reader advertises the sorted times as TIME_STEPS (and TIME_RANGE), so downstream code
 * can ask for any of them (vtkAlgorithm::UpdateTimeStep); a request for time t reads the last
 * step at or before t (the first step without a request). Files are relative to the .pvd's
 * folder. All steps must have the same data type; collections of several parts are refused
 * (part other than 0). Errors (unreadable XML, no DataSet, a missing file) name the file.
 */
#ifndef vtkPxPVDReader_h
#define vtkPxPVDReader_h

#include "ParallaxExplorationModule.h"
#include "vtkDataObjectAlgorithm.h"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

class PARALLAXEXPLORATION_EXPORT vtkPxPVDReader : public vtkDataObjectAlgorithm
{
public:
  static vtkPxPVDReader* New();
  vtkTypeMacro(vtkPxPVDReader, vtkDataObjectAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The .pvd file to read (default: none). */
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  /** Number of time steps (valid after UpdateInformation). */
  int GetNumberOfTimeSteps() const { return static_cast<int>(this->Steps.size()); }
  /** Time of step i (sorted increasing). */
  double GetTimeStep(int i) const { return this->Steps.at(i).first; }
  /** The full path of step i's file. */
  const std::string& GetTimeStepFile(int i) const { return this->Steps.at(i).second; }
  /** The step read by the last update (-1 before one). */
  vtkGetMacro(CurrentStep, int);

protected:
  vtkPxPVDReader();
  ~vtkPxPVDReader() override;
  int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;

private:
  vtkPxPVDReader(const vtkPxPVDReader&) = delete;
  void operator=(const vtkPxPVDReader&) = delete;

  /** Parse the collection into Steps; false (with an error) when it is not usable. */
  bool ReadCollection();

  std::string FileName;
  std::string ParsedFileName;
  std::filesystem::file_time_type ParsedTime;
  std::vector<std::pair<double, std::string>> Steps;
  int DataType = -1;
  int CurrentStep = -1;
};

#endif
