// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxAlgorithmMonitor_h
#define pxAlgorithmMonitor_h

#include "ParallaxCoreModule.h"

#include <string>
#include <vector>

class vtkAlgorithm;
class vtkCallbackCommand;
class vtkObject;

namespace parallax
{
class Reporter;

/**
 * Watches one VTK algorithm while it runs: forwards its ProgressEvents to a Reporter (with a
 * label), aborts it (AbortExecute) when the reporter is cancelled, and collects the
 * ErrorEvents and WarningEvents it raises instead of letting them go to the global output
 * window. VTK readers often report a corrupt file only through such an event and then return
 * an empty output; the caller turns collected errors into a parallax::Error naming the file.
 * Observers are removed on destruction.
 */
class PARALLAXCORE_EXPORT AlgorithmMonitor
{
public:
  AlgorithmMonitor(vtkAlgorithm* algorithm, Reporter* reporter, std::string label);
  ~AlgorithmMonitor();
  AlgorithmMonitor(const AlgorithmMonitor&) = delete;
  AlgorithmMonitor& operator=(const AlgorithmMonitor&) = delete;

  const std::vector<std::string>& errors() const { return this->Errors; }
  const std::vector<std::string>& warnings() const { return this->Warnings; }
  bool aborted() const { return this->Aborted; }
  /** First error, with VTK's "ERROR: In file, line N / vtkXMLReader (0x...): " prefix removed. */
  std::string firstError() const;

  /** Strip VTK's source-location prefix from an error or warning text. */
  static std::string cleanMessage(const std::string& vtkText);

  /**
   * Offer a message that went to VTK's global output window or logger rather than to an
   * observed algorithm (VTK's PLY and legacy readers report a truncated file through
   * vtkGenericWarningMacro or vtkLog and return the partial data). While a monitor is active
   * on the calling thread, an error, or a warning whose text says "error", is added to that
   * monitor's errors, so the read fails instead of returning silently wrong data; returns true
   * when taken. Called by vtkPxOutputWindow; other messages return false and are reported
   * as before.
   */
  static bool captureGlobalMessage(bool isError, const std::string& text);

private:
  static void onEvent(vtkObject* caller, unsigned long eventId, void* clientData, void* callData);

  vtkAlgorithm* Algorithm;
  vtkObject* Executive = nullptr;
  Reporter* Target;
  std::string Label;
  vtkCallbackCommand* Callback;
  unsigned long Tags[4] = { 0, 0, 0, 0 };
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
  bool Aborted = false;
  AlgorithmMonitor* Outer = nullptr; // the monitor active on this thread before this one
};
} // namespace parallax

#endif
