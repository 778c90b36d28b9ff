// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxDatasetInfo_h
#define pxDatasetInfo_h

#include "ParallaxIOModule.h"

#include <array>
#include <string>
#include <vector>

class vtkDataObject;

namespace parallax
{
/** The facts `parallax info` prints and the GUI shows for a loaded data object. */
struct PARALLAXIO_EXPORT DatasetInfo
{
  struct Array
  {
    std::string Name;
    std::string Association; // "point", "cell" or "field"
    std::string DataType;    // "float", "unsigned char", ...
    int Components = 0;
    long long Tuples = 0;
    std::array<double, 2> Range{ 0.0, 0.0 }; // of the magnitude for several components
  };

  std::string File;
  std::string Format;   // the reader's name
  std::string DataType; // VTK class name: vtkPolyData, vtkImageData, ...
  long long FileSize = 0;
  long long Points = 0;
  long long Cells = 0;
  // vtkPolyData cell kinds; zero otherwise.
  long long Verts = 0, Lines = 0, Polys = 0, Strips = 0;
  std::array<int, 3> Dimensions{ 0, 0, 0 }; // structured data only
  std::array<double, 3> Spacing{ 0.0, 0.0, 0.0 };
  std::array<double, 6> Bounds{ 0, 0, 0, 0, 0, 0 };
  long long Blocks = 0; // composite data only
  // vtkHyperTreeGrid only (Cells is then the number of tree nodes, inner ones included).
  long long Trees = 0, Leaves = 0, Levels = 0;
  std::vector<Array> Arrays;

  static DatasetInfo describe(vtkDataObject* data);
  /** Human-readable, several lines. */
  std::string toText() const;
  /** A JSON object (pretty-printed with indent 2). */
  std::string toJson() const;
};
} // namespace parallax

#endif
