// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxHeadTrajectory.h"

#include "pxError.h"

#include <QFile>
#include <QFileInfo>
#include <QStringList>

#include <algorithm>
#include <cmath>

namespace parallax
{
namespace gui
{
namespace
{
const QStringList ShortHeader{ "t", "x", "y", "z" };
const QStringList LongHeader{ "t", "x", "y", "z", "yaw", "pitch", "roll" };
} // namespace

HeadTrajectory HeadTrajectory::load(const QString& path)
{
  QFile file(path);
  if (!file.exists())
  {
    throw Error(path.toStdString(), "file not found");
  }
  if (!file.open(QIODevice::ReadOnly | QIODevice::Text))
  {
    throw Error(path.toStdString(), "cannot read: " + file.errorString().toStdString());
  }
  const QByteArray bytes = file.readAll();
  return parse(QString::fromUtf8(bytes), path);
}

HeadTrajectory HeadTrajectory::parse(const QString& text, const QString& source)
{
  const std::string where = source.toStdString();
  auto fail = [&where](int line, const QString& why)
  {
    throw Error(where,
      (line > 0 ? "line " + std::to_string(line) + ": " : std::string()) + why.toStdString());
  };
  HeadTrajectory out;
  const QStringList lines = text.split('\n');
  bool haveHeader = false;
  int columns = 0;
  for (int i = 0; i < lines.size(); ++i)
  {
    const int lineNo = i + 1;
    const QString line = lines[i].trimmed();
    if (line.isEmpty() || line.startsWith('#'))
    {
      continue;
    }
    QStringList fields = line.split(',');
    for (QString& f : fields)
    {
      f = f.trimmed();
    }
    if (!haveHeader)
    {
      QStringList lower;
      for (const QString& f : fields)
      {
        lower << f.toLower();
      }
      if (lower != ShortHeader && lower != LongHeader)
      {
        fail(lineNo,
          QString("the header must be 't,x,y,z' or 't,x,y,z,yaw,pitch,roll' (is '%1')").arg(line));
      }
      haveHeader = true;
      columns = static_cast<int>(lower.size());
      out.Orientation = columns == 7;
      continue;
    }
    if (fields.size() != columns)
    {
      fail(lineNo,
        QString("expected %1 values (%2), found %3")
          .arg(columns)
          .arg((columns == 7 ? LongHeader : ShortHeader).join(','))
          .arg(fields.size()));
    }
    double v[7] = { 0, 0, 0, 0, 0, 0, 0 };
    for (int k = 0; k < columns; ++k)
    {
      bool ok = false;
      v[k] = fields[k].toDouble(&ok);
      if (!ok || !std::isfinite(v[k]))
      {
        fail(lineNo,
          QString("%1 is not a number ('%2')")
            .arg((columns == 7 ? LongHeader : ShortHeader)[k], fields[k]));
      }
    }
    if (!out.Samples.empty() && !(v[0] > out.Samples.back().T))
    {
      fail(lineNo,
        QString("t must increase from line to line (%1 after %2)")
          .arg(v[0])
          .arg(out.Samples.back().T));
    }
    Sample s;
    s.T = v[0];
    s.Pose.Position = { v[1], v[2], v[3] };
    s.Pose.Yaw = v[4];
    s.Pose.Pitch = v[5];
    s.Pose.Roll = v[6];
    out.Samples.push_back(s);
  }
  if (!haveHeader)
  {
    fail(0, "empty: expected a header line 't,x,y,z[,yaw,pitch,roll]' and samples");
  }
  if (out.Samples.size() < 2)
  {
    fail(0, QString("a trajectory needs at least two samples (found %1)").arg(out.Samples.size()));
  }
  return out;
}

double HeadTrajectory::duration() const
{
  return this->Samples.empty() ? 0.0 : this->Samples.back().T - this->Samples.front().T;
}

HeadPose HeadTrajectory::sample(double elapsed, const HeadPose& orientation) const
{
  HeadPose pose = orientation;
  if (this->Samples.empty())
  {
    return pose;
  }
  const double t = this->Samples.front().T + std::max(0.0, elapsed);
  auto after = std::upper_bound(this->Samples.begin(),
    this->Samples.end(),
    t,
    [](double value, const Sample& s) { return value < s.T; });
  const Sample* a = nullptr;
  const Sample* b = nullptr;
  double f = 0.0;
  if (after == this->Samples.begin())
  {
    a = b = &this->Samples.front();
  }
  else if (after == this->Samples.end())
  {
    a = b = &this->Samples.back();
  }
  else
  {
    b = &*after;
    a = &*(after - 1);
    f = (t - a->T) / (b->T - a->T);
  }
  for (int k = 0; k < 3; ++k)
  {
    pose.Position[k] = a->Pose.Position[k] + f * (b->Pose.Position[k] - a->Pose.Position[k]);
  }
  if (this->Orientation)
  {
    pose.Yaw = a->Pose.Yaw + f * (b->Pose.Yaw - a->Pose.Yaw);
    pose.Pitch = a->Pose.Pitch + f * (b->Pose.Pitch - a->Pose.Pitch);
    pose.Roll = a->Pose.Roll + f * (b->Pose.Roll - a->Pose.Roll);
  }
  return pose;
}
} // namespace gui
} // namespace parallax
