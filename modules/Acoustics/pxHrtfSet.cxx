// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxHrtfSet.h"

#include "pxError.h"

#include <mysofa.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>

namespace parallax
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

std::string attribute(MYSOFA_ATTRIBUTE* attributes, const char* name)
{
  char* value = mysofa_getAttribute(attributes, const_cast<char*>(name));
  return value ? std::string(value) : std::string("(missing)");
}

std::string loadErrorText(int err)
{
  switch (err)
  {
    case MYSOFA_INVALID_FORMAT:
      return "not a SOFA file (no valid HDF5/netCDF-4 structure)";
    case MYSOFA_UNSUPPORTED_FORMAT:
      return "uses an HDF5 feature libmysofa does not support";
    case MYSOFA_NO_MEMORY:
      return "out of memory while reading";
    case MYSOFA_READ_ERROR:
      return "read error (truncated or damaged file)";
    default:
      return "libmysofa could not load it (error " + std::to_string(err) + ")";
  }
}

std::string checkErrorText(int err, MYSOFA_HRTF* h)
{
  switch (err)
  {
    case MYSOFA_INVALID_ATTRIBUTES:
      return "wrong convention or attributes: need Conventions 'SOFA', SOFAConventions "
             "'SimpleFreeFieldHRIR' and DataType 'FIR', found '" +
             attribute(h->attributes, "Conventions") + "', '" +
             attribute(h->attributes, "SOFAConventions") + "', '" +
             attribute(h->attributes, "DataType") + "'";
    case MYSOFA_INVALID_DIMENSIONS:
      return "missing variables or wrong dimensions (need C = 3, I = 1, E = 1, R = 2, M x R x N "
             "Data.IR; found R = " +
             std::to_string(h->R) + ", E = " + std::to_string(h->E) +
             ", M = " + std::to_string(h->M) + ", N = " + std::to_string(h->N) + ")";
    case MYSOFA_INVALID_DIMENSION_LIST:
      return "a variable has the wrong dimension list";
    case MYSOFA_INVALID_COORDINATE_TYPE:
      return "unknown coordinate type (need 'cartesian' or 'spherical')";
    case MYSOFA_ONLY_EMITTER_WITH_ECI_SUPPORTED:
      return "only one emitter per measurement (ECI) is supported";
    case MYSOFA_ONLY_DELAYS_WITH_IR_OR_MR_SUPPORTED:
      return "Data.Delay must have 1 x R or M x R values";
    case MYSOFA_ONLY_THE_SAME_SAMPLING_RATE_SUPPORTED:
      return "sample rate: Data.SamplingRate must be one value for all measurements";
    case MYSOFA_RECEIVERS_WITH_RCI_SUPPORTED:
      return "receiver positions must be R x C (RCI)";
    case MYSOFA_RECEIVERS_WITH_CARTESIAN_SUPPORTED:
      return "receiver positions must be cartesian";
    case MYSOFA_INVALID_RECEIVER_POSITIONS:
      return "receiver positions are not left/right of the head (two ears on the y axis)";
    case MYSOFA_ONLY_SOURCES_WITH_MC_SUPPORTED:
      return "source positions must be M x C";
    default:
      return "not a valid SimpleFreeFieldHRIR file (libmysofa check error " + std::to_string(err) +
             ")";
  }
}

struct SofaDeleter
{
  void operator()(MYSOFA_HRTF* h) const { mysofa_free(h); }
};
}

void sofaDirectionVector(double azimuth, double elevation, double v[3])
{
  const double az = azimuth * Pi / 180.0;
  const double el = elevation * Pi / 180.0;
  v[0] = std::cos(el) * std::cos(az);
  v[1] = std::cos(el) * std::sin(az);
  v[2] = std::sin(el);
}

HrtfSet::HrtfSet(double sampleRate,
  int taps,
  std::vector<HrtfDirection> directions,
  std::vector<float> irs)
  : SampleRate(sampleRate)
  , FileSampleRate(sampleRate)
  , Taps(taps)
  , Directions(std::move(directions))
  , Irs(std::move(irs))
{
  if (!(sampleRate > 0) || taps <= 0 || this->Directions.empty() ||
      this->Irs.size() != this->Directions.size() * 2 * static_cast<std::size_t>(taps))
  {
    throw Error("HRTF", "inconsistent HRIR data (rate, taps, directions and samples)");
  }
}

std::string HrtfSet::defaultPath()
{
  if (const char* env = std::getenv("PARALLAX_HRTF"))
  {
    if (*env)
    {
      return env;
    }
  }
  return PARALLAX_DEFAULT_SOFA;
}

HrtfSet HrtfSet::load(const std::string& path, double sampleRate)
{
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
  {
    throw Error(path, "no such file");
  }
  if (std::filesystem::is_directory(path, ec))
  {
    throw Error(path, "is a folder, not a SOFA file");
  }
  {
    // libmysofa reads any HDF5 file; refuse other files before handing them over.
    std::ifstream in(path, std::ios::binary);
    char magic[8] = {};
    in.read(magic, 8);
    if (in.gcount() < 8 || std::string(magic, 8) != std::string("\x89HDF\r\n\x1a\n", 8))
    {
      throw Error(path, "not a SOFA file (no HDF5 signature; SOFA files are netCDF-4/HDF5)");
    }
  }
  int err = 0;
  std::unique_ptr<MYSOFA_HRTF, SofaDeleter> h(mysofa_load(path.c_str(), &err));
  if (!h || err != MYSOFA_OK)
  {
    throw Error(path, loadErrorText(err));
  }
  err = mysofa_check(h.get());
  if (err != MYSOFA_OK)
  {
    throw Error(path, checkErrorText(err, h.get()));
  }
  if (h->R != 2)
  {
    throw Error(path, "need two receivers (ears), found " + std::to_string(h->R));
  }
  if (h->M == 0 || h->N == 0 || h->DataIR.elements != h->M * h->R * h->N ||
      h->SourcePosition.elements != h->M * 3)
  {
    throw Error(path, "missing variables: Data.IR or SourcePosition is empty or the wrong size");
  }
  if (h->DataSamplingRate.elements != 1 || !std::isfinite(h->DataSamplingRate.values[0]) ||
      !(h->DataSamplingRate.values[0] > 0))
  {
    throw Error(path, "sample rate: Data.SamplingRate must be one positive value");
  }
  if (sampleRate != 0 && !(sampleRate >= 8000 && sampleRate <= 384000))
  {
    throw Error(
      path, "cannot resample to " + std::to_string(sampleRate) + " Hz (need 8000 to 384000 Hz)");
  }
  HrtfSet set;
  set.Path = path;
  set.Title = attribute(h->attributes, "Title");
  set.FileSampleRate = h->DataSamplingRate.values[0];

  // Ear order from the receivers' y coordinate (left ear at +y); computed before resampling.
  mysofa_tocartesian(h.get());
  bool swapEars = false;
  if (h->ReceiverPosition.elements >= 6)
  {
    swapEars = h->ReceiverPosition.values[1] < h->ReceiverPosition.values[4];
  }
  // Delays in whole samples of the file's rate, put into the IRs below.
  std::vector<int> delays(static_cast<std::size_t>(h->M) * 2, 0);
  if (h->DataDelay.elements == h->R || h->DataDelay.elements == h->M * h->R)
  {
    for (unsigned m = 0; m < h->M; ++m)
    {
      for (unsigned r = 0; r < 2; ++r)
      {
        const float d =
          h->DataDelay.elements == h->R ? h->DataDelay.values[r] : h->DataDelay.values[m * 2 + r];
        if (!std::isfinite(d) || d < 0 || d > 1e6)
        {
          throw Error(path, "Data.Delay holds an invalid value");
        }
        delays[m * 2 + r] = static_cast<int>(std::lround(d));
      }
    }
  }
  if (sampleRate > 0 && std::fabs(sampleRate - set.FileSampleRate) > 1e-6)
  {
    const double ratio = sampleRate / set.FileSampleRate;
    const int rc = mysofa_resample(h.get(), static_cast<float>(sampleRate));
    if (rc != MYSOFA_OK)
    {
      throw Error(path, "resampling to " + std::to_string(sampleRate) + " Hz failed");
    }
    for (int& d : delays)
    {
      d = static_cast<int>(std::lround(d * ratio));
    }
    set.SampleRate = sampleRate;
  }
  else
  {
    set.SampleRate = set.FileSampleRate;
  }
  int maxDelay = 0;
  for (int d : delays)
  {
    maxDelay = std::max(maxDelay, d);
  }
  const int n = static_cast<int>(h->N);
  set.Taps = n + maxDelay;
  mysofa_tospherical(h.get());
  set.Directions.resize(h->M);
  set.Irs.assign(static_cast<std::size_t>(h->M) * 2 * set.Taps, 0.0f);
  for (unsigned m = 0; m < h->M; ++m)
  {
    const float* p = h->SourcePosition.values + 3 * m;
    HrtfDirection& d = set.Directions[m];
    d.Azimuth = p[0];
    d.Elevation = p[1];
    d.Distance = p[2];
    if (!std::isfinite(d.Azimuth) || !std::isfinite(d.Elevation) || !std::isfinite(d.Distance))
    {
      throw Error(path, "source position " + std::to_string(m) + " is not finite");
    }
    for (int ear = 0; ear < 2; ++ear)
    {
      const int r = swapEars ? 1 - ear : ear;
      const float* src = h->DataIR.values + (static_cast<std::size_t>(m) * 2 + r) * n;
      float* dst =
        set.Irs.data() + (static_cast<std::size_t>(m) * 2 + ear) * set.Taps + delays[m * 2 + r];
      for (int i = 0; i < n; ++i)
      {
        if (!std::isfinite(src[i]))
        {
          throw Error(
            path, "Data.IR holds a non-finite sample (measurement " + std::to_string(m) + ")");
        }
        dst[i] = src[i];
      }
    }
  }
  return set;
}

const float* HrtfSet::ir(int index, int ear) const
{
  return this->Irs.data() + (static_cast<std::size_t>(index) * 2 + ear) * this->Taps;
}

int HrtfSet::nearest(double azimuth, double elevation) const
{
  double q[3];
  sofaDirectionVector(azimuth, elevation, q);
  int best = 0;
  double bestDot = -2;
  for (int i = 0; i < this->size(); ++i)
  {
    double v[3];
    sofaDirectionVector(this->Directions[i].Azimuth, this->Directions[i].Elevation, v);
    const double d = v[0] * q[0] + v[1] * q[1] + v[2] * q[2];
    if (d > bestDot)
    {
      bestDot = d;
      best = i;
    }
  }
  return best;
}
} // namespace parallax
