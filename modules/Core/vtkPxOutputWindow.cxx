// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkPxOutputWindow.h"

#include "pxAlgorithmMonitor.h"
#include "pxReporter.h"

#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>

#include <mutex>
#include <string>

namespace
{
// VTK 9.1 sends each vtkErrorMacro/vtkWarningMacro text to vtkLogger first and then to the
// output window; direct vtkLog() calls (e.g. inside vtkPLY) reach only vtkLogger. Both are
// forwarded; the most recent logger text is remembered so the output window can drop the
// duplicate.
std::mutex lastLoggedMutex;
std::string lastLogged;
parallax::Reporter* loggerTarget = nullptr;

void onLog(void*, const vtkLogger::Message& message)
{
  if (!loggerTarget || !message.message)
  {
    return;
  }
  const std::string text = parallax::AlgorithmMonitor::cleanMessage(message.message);
  {
    std::lock_guard<std::mutex> lock(lastLoggedMutex);
    lastLogged = text;
  }
  if (parallax::AlgorithmMonitor::captureGlobalMessage(
        message.verbosity <= vtkLogger::VERBOSITY_ERROR, text))
  {
    return; // the running reader or filter fails with this message
  }
  loggerTarget->message(message.verbosity <= vtkLogger::VERBOSITY_ERROR
                          ? parallax::Severity::Error
                          : parallax::Severity::Warning,
    "VTK: " + text);
}
} // namespace

vtkStandardNewMacro(vtkPxOutputWindow);

vtkPxOutputWindow::vtkPxOutputWindow() = default;
vtkPxOutputWindow::~vtkPxOutputWindow() = default;

void vtkPxOutputWindow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Reporter: " << static_cast<void*>(this->Reporter) << "\n";
}

void vtkPxOutputWindow::DisplayText(const char* text)
{
  if (!this->Reporter || !text)
  {
    return;
  }
  parallax::Severity severity = parallax::Severity::Info;
  switch (this->GetCurrentMessageType())
  {
    case vtkOutputWindow::MESSAGE_TYPE_ERROR:
      severity = parallax::Severity::Error;
      break;
    case vtkOutputWindow::MESSAGE_TYPE_WARNING:
    case vtkOutputWindow::MESSAGE_TYPE_GENERIC_WARNING:
      severity = parallax::Severity::Warning;
      break;
    case vtkOutputWindow::MESSAGE_TYPE_DEBUG:
      severity = parallax::Severity::Debug;
      break;
    default:
      break;
  }
  const std::string message = parallax::AlgorithmMonitor::cleanMessage(text);
  {
    std::lock_guard<std::mutex> lock(lastLoggedMutex);
    if (!lastLogged.empty() && lastLogged == message)
    {
      lastLogged.clear(); // already reported through vtkLogger
      return;
    }
  }
  if (parallax::AlgorithmMonitor::captureGlobalMessage(
        this->GetCurrentMessageType() == vtkOutputWindow::MESSAGE_TYPE_ERROR, message))
  {
    return; // the running reader or filter fails with this message
  }
  this->Reporter->message(severity, "VTK: " + message);
}

void vtkPxOutputWindow::Install(parallax::Reporter* reporter)
{
  vtkNew<vtkPxOutputWindow> window;
  window->SetReporter(reporter);
  vtkOutputWindow::SetInstance(window);
  // vtkLogger prints to stderr on its own; route it to the reporter instead.
  static bool callbackAdded = false;
  if (callbackAdded)
  {
    vtkLogger::RemoveCallback("parallax");
    callbackAdded = false;
  }
  loggerTarget = reporter;
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  if (reporter)
  {
    vtkLogger::AddCallback("parallax", &onLog, nullptr, vtkLogger::VERBOSITY_WARNING);
    callbackAdded = true;
  }
}
