// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxArrayStatistics.h"

#include "pxColorMapping.h"
#include "pxError.h"

#include <vtkDataArray.h>
#include <vtkDataSet.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace parallax
{
ArrayStatistics ArrayStatistics::compute(vtkDataSet* data, const std::string& spec, int bins)
{
  if (bins < 1)
  {
    throw Error("--bins", "the histogram needs at least 1 bin, got " + std::to_string(bins));
  }
  const ColorBy which = ColorBy::parse(spec);
  ArrayStatistics s;
  vtkDataArray* a = ColorMapping::findArray(data, which, &s.CellData);
  s.Array = which.Array;
  const int nc = a->GetNumberOfComponents();
  s.Component = nc == 1 ? -1 : which.Component;
  std::vector<double> values;
  values.reserve(static_cast<std::size_t>(a->GetNumberOfTuples()));
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    double v = 0.0;
    if (nc == 1 || s.Component >= 0)
    {
      v = a->GetComponent(i, nc == 1 ? 0 : s.Component);
    }
    else
    {
      for (int k = 0; k < nc; ++k)
      {
        v += a->GetComponent(i, k) * a->GetComponent(i, k);
      }
      v = std::sqrt(v);
    }
    if (std::isfinite(v))
    {
      values.push_back(v);
    }
    else
    {
      ++s.NonFinite;
    }
  }
  if (values.empty())
  {
    throw Error(s.Array, "has no finite value");
  }
  s.Count = static_cast<long long>(values.size());
  s.Minimum = std::numeric_limits<double>::infinity();
  s.Maximum = -s.Minimum;
  double sum = 0.0;
  for (double v : values)
  {
    s.Minimum = std::min(s.Minimum, v);
    s.Maximum = std::max(s.Maximum, v);
    sum += v;
  }
  s.Mean = sum / static_cast<double>(s.Count);
  double squares = 0.0; // two passes: no cancellation for large offsets
  for (double v : values)
  {
    squares += (v - s.Mean) * (v - s.Mean);
  }
  s.StandardDeviation = std::sqrt(squares / static_cast<double>(s.Count));
  s.Histogram.assign(static_cast<std::size_t>(bins), 0);
  const double width = (s.Maximum - s.Minimum) / bins;
  for (double v : values)
  {
    int bin = width > 0.0 ? static_cast<int>((v - s.Minimum) / width) : 0;
    bin = std::min(std::max(bin, 0), bins - 1);
    ++s.Histogram[static_cast<std::size_t>(bin)];
  }
  return s;
}

double ArrayStatistics::binEdge(int i) const
{
  const int bins = static_cast<int>(this->Histogram.size());
  return this->Minimum + (this->Maximum - this->Minimum) * i / (bins > 0 ? bins : 1);
}

std::string ArrayStatistics::toJson() const
{
  nlohmann::json edges = nlohmann::json::array();
  for (int i = 0; i <= static_cast<int>(this->Histogram.size()); ++i)
  {
    edges.push_back(this->binEdge(i));
  }
  const nlohmann::json j{ { "array", this->Array },
    { "association", this->CellData ? "cell" : "point" },
    { "component",
      this->Component < 0 ? nlohmann::json("magnitude") : nlohmann::json(this->Component) },
    { "count", this->Count },
    { "non_finite", this->NonFinite },
    { "min", this->Minimum },
    { "max", this->Maximum },
    { "mean", this->Mean },
    { "std", this->StandardDeviation },
    { "histogram", this->Histogram },
    { "bin_edges", edges } };
  return j.dump(2);
}

std::string ArrayStatistics::toText() const
{
  std::ostringstream out;
  out << std::setprecision(8);
  out << "Array:      " << (this->CellData ? "cell " : "point ") << this->Array;
  if (this->Component >= 0)
  {
    out << "[" << this->Component << "]";
  }
  out << "\nCount:      " << this->Count;
  if (this->NonFinite > 0)
  {
    out << " (+" << this->NonFinite << " not finite)";
  }
  out << "\nRange:      [" << this->Minimum << ", " << this->Maximum
      << "]\nMean:       " << this->Mean << "\nStd dev:    " << this->StandardDeviation
      << "\nHistogram:\n";
  long long most = 1;
  for (long long n : this->Histogram)
  {
    most = std::max(most, n);
  }
  for (std::size_t i = 0; i < this->Histogram.size(); ++i)
  {
    const auto bar = static_cast<std::size_t>(40.0 * this->Histogram[i] / most + 0.5);
    out << "  [" << std::setw(12) << this->binEdge(static_cast<int>(i)) << ", " << std::setw(12)
        << this->binEdge(static_cast<int>(i) + 1) << ") " << std::setw(10) << this->Histogram[i]
        << " " << std::string(bar, '#') << "\n";
  }
  return out.str();
}
} // namespace parallax
