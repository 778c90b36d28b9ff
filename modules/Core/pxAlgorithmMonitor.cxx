// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxAlgorithmMonitor.h"

#include "pxReporter.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>

#include <algorithm>
#include <cctype>

namespace parallax
{
namespace
{
// The innermost monitor on each thread (the GUI reads scenes on worker threads).
thread_local AlgorithmMonitor* activeMonitor = nullptr;
}

AlgorithmMonitor::AlgorithmMonitor(vtkAlgorithm* algorithm, Reporter* reporter, std::string label)
  : Algorithm(algorithm)
  , Target(reporter)
  , Label(std::move(label))
  , Callback(vtkCallbackCommand::New())
{
  this->Callback->SetClientData(this);
  this->Callback->SetCallback(&AlgorithmMonitor::onEvent);
  this->Tags[0] = algorithm->AddObserver(vtkCommand::ProgressEvent, this->Callback);
  this->Tags[1] = algorithm->AddObserver(vtkCommand::ErrorEvent, this->Callback);
  this->Tags[2] = algorithm->AddObserver(vtkCommand::WarningEvent, this->Callback);
  // The executive reports "Algorithm ... returned failure for request" when RequestData
  // returns 0; observed here it joins the errors (after the algorithm's own message) instead of
  // going to the global output window as a second, cryptic error.
  this->Executive = algorithm->GetExecutive();
  this->Tags[3] = this->Executive->AddObserver(vtkCommand::ErrorEvent, this->Callback);
  this->Outer = activeMonitor;
  activeMonitor = this;
}

AlgorithmMonitor::~AlgorithmMonitor()
{
  for (int i = 0; i < 3; ++i)
  {
    this->Algorithm->RemoveObserver(this->Tags[i]);
  }
  this->Executive->RemoveObserver(this->Tags[3]);
  this->Callback->Delete();
  activeMonitor = this->Outer;
}

bool AlgorithmMonitor::captureGlobalMessage(bool isError, const std::string& text)
{
  if (!activeMonitor)
  {
    return false;
  }
  std::string lower = text;
  std::transform(lower.begin(),
    lower.end(),
    lower.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (!isError && lower.find("error") == std::string::npos)
  {
    return false;
  }
  activeMonitor->Errors.push_back(text);
  return true;
}

std::string AlgorithmMonitor::firstError() const
{
  return this->Errors.empty() ? std::string() : this->Errors.front();
}

std::string AlgorithmMonitor::cleanMessage(const std::string& vtkText)
{
  // VTK formats: "ERROR: In /path/file.cxx, line 123\nvtkClass (0x55...): message\n\n"
  // ("Warning: In", "Generic Warning: In" alike); vtkLogger gives "vtkClass (0x..): message".
  std::string text = vtkText;
  for (const char* prefix : { "ERROR: In ", "Warning: In ", "Generic Warning: In " })
  {
    if (text.rfind(prefix, 0) == 0)
    {
      const auto newline = text.find('\n');
      text = newline == std::string::npos ? std::string() : text.substr(newline + 1);
      break;
    }
  }
  const auto close = text.find("): ");
  if (text.rfind("vtk", 0) == 0 && close != std::string::npos && text.find(" (0x") < close)
  {
    text = text.substr(close + 3);
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ' || text.back() == '\r'))
  {
    text.pop_back();
  }
  for (char& c : text)
  {
    if (c == '\n')
    {
      c = ' ';
    }
  }
  return text;
}

void AlgorithmMonitor::onEvent(vtkObject* caller,
  unsigned long eventId,
  void* clientData,
  void* callData)
{
  auto* self = static_cast<AlgorithmMonitor*>(clientData);
  if (caller == self->Executive)
  {
    if (eventId == vtkCommand::ErrorEvent)
    {
      self->Errors.push_back(cleanMessage(callData ? static_cast<const char*>(callData) : ""));
      // Only the first line ("Algorithm vtkX(0x...) returned failure for request: ...") says
      // anything; the information dump after it does not.
      std::string& text = self->Errors.back();
      const auto dump = text.find(": vtkInformation");
      if (dump != std::string::npos)
      {
        text.erase(dump);
      }
    }
    return;
  }
  switch (eventId)
  {
    case vtkCommand::ProgressEvent:
    {
      const double fraction = callData ? *static_cast<double*>(callData) : 0.0;
      if (self->Target)
      {
        self->Target->progress(fraction, self->Label);
        if (self->Target->cancelled())
        {
          self->Algorithm->SetAbortExecute(1);
          self->Aborted = true;
        }
      }
      break;
    }
    case vtkCommand::ErrorEvent:
      self->Errors.push_back(cleanMessage(callData ? static_cast<const char*>(callData) : ""));
      break;
    case vtkCommand::WarningEvent:
    {
      std::string text = cleanMessage(callData ? static_cast<const char*>(callData) : "");
      if (self->Target)
      {
        self->Target->warning(self->Label + ": " + text);
      }
      self->Warnings.push_back(std::move(text));
      break;
    }
    default:
      break;
  }
}
} // namespace parallax
