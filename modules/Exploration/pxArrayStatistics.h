// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxArrayStatistics_h
#define pxArrayStatistics_h

#include "ParallaxExplorationModule.h"

#include <string>
#include <vector>

class vtkDataSet;

namespace parallax
{
/**
 * Statistics of one array (a component or the magnitude): count, range, mean, standard
 * deviation and a histogram of equal-width bins over the range (the top edge belongs to the
 * last bin). Non-finite values are counted apart and left out.
 */
struct PARALLAXEXPLORATION_EXPORT ArrayStatistics
{
  std::string Array;
  bool CellData = false;
  int Component = -1; // -1: magnitude (or the value of a 1-component array)
  long long Count = 0;
  long long NonFinite = 0;
  double Minimum = 0.0;
  double Maximum = 0.0;
  double Mean = 0.0;
  double StandardDeviation = 0.0; // population (divides by Count)
  std::vector<long long> Histogram;

  /**
   * Statistics of the array spec names ("[point:|cell:]NAME[:COMPONENT]", as --color-by) with
   * bins histogram bins (>= 1). Throws parallax::Error (unknown array, no finite value).
   */
  static ArrayStatistics compute(vtkDataSet* data, const std::string& spec, int bins = 16);
  /** The lower edge of histogram bin i. */
  double binEdge(int i) const;
  std::string toJson() const;
  std::string toText() const;
};
} // namespace parallax

#endif
