// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxLineChart_h
#define pxLineChart_h

#include <string>
#include <vector>

namespace parallax
{
/** A line chart rendered headless with VTK's charts (vtkChartXY) and written as PNG. */
struct LineChart
{
  struct Series
  {
    std::string Name;
    std::vector<double> Y;
  };
  std::string Title;
  std::string XLabel;
  std::string YLabel;
  std::vector<double> X;
  std::vector<Series> Lines;
  int Width = 900;
  int Height = 560;

  /** Render and write atomically; throws parallax::Error. */
  void writePng(const std::string& path) const;
};
} // namespace parallax

#endif
