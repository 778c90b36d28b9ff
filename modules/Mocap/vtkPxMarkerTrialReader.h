// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef vtkPxMarkerTrialReader_h
#define vtkPxMarkerTrialReader_h

#include "ParallaxMocapModule.h"

#include <vtkPolyDataAlgorithm.h>

#include <memory>
#include <string>
#include <vector>

class vtkTable;

namespace parallax
{
struct C3DFile;
}

/**
 * Time-aware reader of motion-capture trials (C3D, TRC, marker CSV, BVH joints), over the
 * plain C++ readers of this module. RequestInformation advertises TIME_STEPS (frame f at
 * f / rate seconds) and TIME_RANGE.
 *
 * - Output 0 (vtkPolyData): the markers of the frame at the requested time (the nearest
 *   frame at or before it; without a requested time the first frame with a valid marker).
 *   One point per marker; invalid samples are NaN points without a vertex cell, so bounds and
 *   rendering see the valid markers only. Point data: "Label" (vtkStringArray), "Valid"
 *   (unsigned char 0/1), "Residual" (float, negative = invalid). Field data: "Frame" (the
 *   file's frame number) and "Time".
 * - Output 1 (vtkTable): the whole trajectories: "Frame", "Time", then <label>_X, _Y, _Z
 *   (NaN where invalid).
 * - Output 2 (vtkTable): C3D analog channels: "Time" and one column per channel (scaled
 *   values). Empty for other formats.
 * - Output 3 (vtkPolyData): the C3D ROTATION group's poses at the frame (sample frame x
 *   ROTATION ratio): one point per rotation at its translation, a vertex for the valid ones
 *   (invalid: NaN point, no vertex). Point data: "Label", "Valid" (0/1), "Reliability",
 *   "Orientation" (9 components, the rotation matrix row-major: R00 R01 R02 R10 ...), and
 *   "AxisX", "AxisY", "AxisZ" (the matrix columns: the body's axes in lab coordinates, for
 *   oriented glyphs, vtkGlyph3D with one of them as the orientation vectors). Field data as
 *   output 0. Empty (no points) for files without rotations.
 * - Output 4 (vtkTable): whole rotation trajectories: "Sample", "Time", then for every
 *   rotation <label>_R00 .. <label>_R22, <label>_PX, _PY, _PZ (NaN where invalid) and
 *   <label>_Reliability.
 * The tables are built once per file (a second copy of the samples), and only while
 * ReadTables is on (default); switch it off when only the markers per frame are needed.
 *
 * The file is parsed once and kept until FileName changes; GetFile() shares the parsed file
 * (the app charts it without reading it again). Errors are reported with vtkErrorMacro as
 * "<file>: <reason>" and kept in GetLastError().
 */
class PARALLAXMOCAP_EXPORT vtkPxMarkerTrialReader : public vtkPolyDataAlgorithm
{
public:
  static vtkPxMarkerTrialReader* New();
  vtkTypeMacro(vtkPxMarkerTrialReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  vtkSetMacro(ReadTables, bool);
  vtkGetMacro(ReadTables, bool);
  vtkBooleanMacro(ReadTables, bool);

  vtkTable* GetTrajectoriesOutput();
  vtkTable* GetAnalogOutput();
  vtkPolyData* GetRotationsOutput();
  vtkTable* GetRotationTrajectoriesOutput();

  /**
   * The parsed trial (after UpdateInformation; markers in Points for every format, analog
   * channels and rotations for C3D). Valid until FileName changes and the reader updates.
   */
  const parallax::C3DFile& GetFile() const;
  /** "<file>: <reason>" of the last failed load, "" after a successful one. */
  const std::string& GetLastError() const;

  /** Frames and markers of the loaded trial (after UpdateInformation). */
  vtkIdType GetNumberOfFrames() const;
  vtkIdType GetNumberOfMarkers() const;
  /** The file's quirks (C3D) and other reader warnings. */
  const std::vector<std::string>& GetWarnings() const;

protected:
  vtkPxMarkerTrialReader();
  ~vtkPxMarkerTrialReader() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  char* FileName = nullptr;
  bool ReadTables = true;

private:
  vtkPxMarkerTrialReader(const vtkPxMarkerTrialReader&) = delete;
  void operator=(const vtkPxMarkerTrialReader&) = delete;

  bool Load();

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
