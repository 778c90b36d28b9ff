// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class vtkPxLASReader
 * @brief Reads ASPRS LAS 1.0-1.4 point clouds (point data formats 0-10) into vtkPolyData.
 *
 * No LAS library is packaged for Debian 12; this is a small reader of the public header
 * block and the point records (ASPRS LAS specification 1.4 R15, tables 3 and 7-17). Points are
 * X*scale+offset (double precision, so projected coordinates keep their millimetres), one
 * vertex cell each, with the point arrays Intensity, ReturnNumber, NumberOfReturns,
 * Classification, ScanAngle (degrees), UserData and PointSourceId, GpsTime (formats 1, 3-10),
 * RGB (formats 2, 3, 5, 7, 8, 10: unsigned char scaled from 16 bits, set as scalars) and NIR
 * (formats 8, 10). Variable length records and waveform packets are skipped. A file whose
 * header is inconsistent (signature, sizes, a point format the version does not have, fewer
 * bytes than the records need) fails with an error that says what is wrong.
 */
#ifndef vtkPxLASReader_h
#define vtkPxLASReader_h

#include "ParallaxExplorationModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class PARALLAXEXPLORATION_EXPORT vtkPxLASReader : public vtkPolyDataAlgorithm
{
public:
  static vtkPxLASReader* New();
  vtkTypeMacro(vtkPxLASReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The file to read (default: none). */
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /** Header facts, valid after an update. */
  vtkGetMacro(VersionMajor, int);
  vtkGetMacro(VersionMinor, int);
  vtkGetMacro(PointDataFormat, int);
  vtkGetMacro(PointDataRecordLength, int);
  vtkGetMacro(NumberOfPointRecords, vtkIdType);
  vtkGetMacro(NumberOfVariableLengthRecords, int);
  vtkGetVector3Macro(Scale, double);
  vtkGetVector3Macro(Offset, double);
  /** The header's extent: min x, max x, min y, max y, min z, max z (VTK bounds order). */
  vtkGetVector6Macro(HeaderBounds, double);
  const std::string& GetSystemIdentifier() const { return this->SystemIdentifier; }
  const std::string& GetGeneratingSoftware() const { return this->GeneratingSoftware; }
  ///@}

protected:
  vtkPxLASReader();
  ~vtkPxLASReader() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkPxLASReader(const vtkPxLASReader&) = delete;
  void operator=(const vtkPxLASReader&) = delete;

  std::string FileName;
  int VersionMajor = 0;
  int VersionMinor = 0;
  int PointDataFormat = -1;
  int PointDataRecordLength = 0;
  vtkIdType NumberOfPointRecords = 0;
  int NumberOfVariableLengthRecords = 0;
  double Scale[3] = { 0, 0, 0 };
  double Offset[3] = { 0, 0, 0 };
  double HeaderBounds[6] = { 0, 0, 0, 0, 0, 0 };
  std::string SystemIdentifier;
  std::string GeneratingSoftware;
};

#endif
