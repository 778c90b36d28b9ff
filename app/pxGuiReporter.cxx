// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxGuiReporter.h"

#include <algorithm>
#include <cmath>

namespace parallax
{
namespace gui
{
namespace
{
constexpr int MaxHistory = 10000;
}

GuiReporter::GuiReporter(QObject* parent)
  : QObject(parent)
{
}

GuiReporter::~GuiReporter() = default;

void GuiReporter::message(parallax::Severity severity, const std::string& text)
{
  const QString qtext = QString::fromStdString(text);
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    this->History.append(QString::fromLatin1(parallax::severityName(severity)) + ": " + qtext);
    if (this->History.size() > MaxHistory)
    {
      this->History.removeFirst();
    }
  }
  emit this->messageReported(static_cast<int>(severity), qtext);
}

void GuiReporter::progress(double fraction, const std::string& label)
{
  const double f = std::isfinite(fraction) ? std::min(1.0, std::max(0.0, fraction)) : 0.0;
  const QString qlabel = QString::fromStdString(label);
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    const auto now = std::chrono::steady_clock::now();
    const bool sameStep = qlabel == this->LastLabel;
    const bool small = std::abs(f - this->LastFraction) < 0.01;
    const bool recent = now - this->LastEmit < std::chrono::milliseconds(20);
    if (sameStep && f < 1.0 && (small || recent))
    {
      return;
    }
    this->LastLabel = qlabel;
    this->LastFraction = f;
    this->LastEmit = now;
  }
  emit this->progressReported(f, qlabel);
}

QStringList GuiReporter::history() const
{
  std::lock_guard<std::mutex> lock(this->Mutex);
  return this->History;
}
} // namespace gui
} // namespace parallax
