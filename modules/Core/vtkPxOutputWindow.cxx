// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkPxOutputWindow.h"

#include "pxAlgorithmMonitor.h"
#include "pxReporter.h"

#include <vtkNew.h>
#include <vtkObjectFactory.h>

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
  this->Reporter->message(severity, "VTK: " + parallax::AlgorithmMonitor::cleanMessage(text));
}

void vtkPxOutputWindow::Install(parallax::Reporter* reporter)
{
  vtkNew<vtkPxOutputWindow> window;
  window->SetReporter(reporter);
  vtkOutputWindow::SetInstance(window);
}
