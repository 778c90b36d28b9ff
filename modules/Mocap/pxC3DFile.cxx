// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxC3DFile.h"

namespace parallax
{
std::size_t C3DParameter::elementCount() const
{
  std::size_t n = 1;
  for (int d : this->Dimensions)
  {
    n *= static_cast<std::size_t>(d);
  }
  return n;
}

long long C3DParameter::unsignedValue(std::size_t i) const
{
  const double v = this->value(i, 0.0);
  if (this->Type == 2 && v < 0.0)
  {
    return static_cast<long long>(v) + 65536;
  }
  return static_cast<long long>(v);
}

const C3DParameter* C3DGroup::find(const std::string& name) const
{
  for (const auto& p : this->Parameters)
  {
    if (p.Name == name)
    {
      return &p;
    }
  }
  return nullptr;
}

C3DParameter* C3DGroup::find(const std::string& name)
{
  for (auto& p : this->Parameters)
  {
    if (p.Name == name)
    {
      return &p;
    }
  }
  return nullptr;
}

const C3DGroup* C3DFile::group(const std::string& name) const
{
  for (const auto& g : this->Groups)
  {
    if (g.Name == name)
    {
      return &g;
    }
  }
  return nullptr;
}

C3DGroup* C3DFile::group(const std::string& name)
{
  for (auto& g : this->Groups)
  {
    if (g.Name == name)
    {
      return &g;
    }
  }
  return nullptr;
}

const C3DParameter* C3DFile::parameter(const std::string& group, const std::string& name) const
{
  const C3DGroup* g = this->group(group);
  return g ? g->find(name) : nullptr;
}

C3DGroup& C3DFile::ensureGroup(const std::string& name)
{
  if (C3DGroup* g = this->group(name))
  {
    return *g;
  }
  C3DGroup g;
  g.Name = name;
  this->Groups.push_back(std::move(g));
  return this->Groups.back();
}

C3DFile makeC3DFile(const MarkerTrial& trial)
{
  C3DFile file;
  file.Points = trial;
  if (file.Points.Descriptions.size() != file.Points.Labels.size())
  {
    file.Points.Descriptions.resize(file.Points.Labels.size());
  }
  file.FloatStorage = true;
  file.PointScale = 1.0;
  file.CameraMasks.assign(trial.Frames * trial.markerCount(), 0);
  file.AnalogRate = trial.Rate;
  return file;
}
} // namespace parallax
