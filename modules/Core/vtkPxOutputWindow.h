// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class vtkPxOutputWindow
 * @brief Routes VTK's global warnings and errors to a parallax::Reporter.
 *
 * Installed once per process (Install()), so the CLI prints VTK messages as
 * "parallax: warning: ..." lines on stderr and the GUI shows them in its log panel instead of
 * a VTK console window. Messages from algorithms watched by parallax::AlgorithmMonitor do not
 * reach it: the monitor's observers consume them.
 */
#ifndef vtkPxOutputWindow_h
#define vtkPxOutputWindow_h

#include "ParallaxCoreModule.h"
#include "vtkOutputWindow.h"

namespace parallax
{
class Reporter;
}

class PARALLAXCORE_EXPORT vtkPxOutputWindow : public vtkOutputWindow
{
public:
  static vtkPxOutputWindow* New();
  vtkTypeMacro(vtkPxOutputWindow, vtkOutputWindow);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Where messages go; nullptr drops them. The reporter must outlive the window's use. */
  void SetReporter(parallax::Reporter* reporter) { this->Reporter = reporter; }
  parallax::Reporter* GetReporter() const { return this->Reporter; }

  void DisplayText(const char* text) override;

  /** Make a vtkPxOutputWindow the process-wide VTK output window, reporting to reporter. */
  static void Install(parallax::Reporter* reporter);

protected:
  vtkPxOutputWindow();
  ~vtkPxOutputWindow() override;

private:
  vtkPxOutputWindow(const vtkPxOutputWindow&) = delete;
  void operator=(const vtkPxOutputWindow&) = delete;

  parallax::Reporter* Reporter = nullptr;
};

#endif
