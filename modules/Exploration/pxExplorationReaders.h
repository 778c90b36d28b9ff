// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxExplorationReaders_h
#define pxExplorationReaders_h

#include "ParallaxExplorationModule.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkImageData;

namespace parallax
{
class ReaderRegistry;

/**
 * Add the exploration formats to registry: MetaImage (.mhd .mha, vtkMetaImageReader), NRRD
 * (.nrrd .nhdr, vtkNrrdReader), DICOM (.dcm: the whole series in the file's folder, through
 * GDCM's VTK bridge), LAS point clouds (.las, vtkPxLASReader), ParaView collections of time
 * steps (.pvd, vtkPxPVDReader: the first step, with TIME_STEPS advertised) and the geo formats read
 * through GDAL/OGR (.gpx .geojson .dem .gtx, see pxGeoReader.h; lat/lon data without an origin is
 * placed around its own first point).
 */
PARALLAXEXPLORATION_EXPORT void registerExplorationReaders(ReaderRegistry& registry);

/** The files of one DICOM series, sorted along the slice normal, and the slice spacing. */
struct PARALLAXEXPLORATION_EXPORT DicomSeries
{
  std::vector<std::string> Files;
  double SliceSpacing = 0.0;
  std::string SeriesUid;

  /**
   * The series that file (a .dcm file, or a folder: its first series) belongs to: every file
   * of the folder with the same Series Instance UID, sorted by Image Position (Patient)
   * along the normal of Image Orientation (Patient). Throws parallax::Error naming the file
   * and the reason (no DICOM files, no image position, slices not parallel or not equally
   * spaced).
   */
  static DicomSeries find(const std::string& fileOrFolder);
  /** Read the sorted series into a volume through vtkGDCMImageReader. Throws parallax::Error. */
  vtkSmartPointer<vtkImageData> read() const;
};
} // namespace parallax

#endif
