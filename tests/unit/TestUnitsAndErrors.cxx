// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxAlgorithmMonitor.h"
#include "pxError.h"
#include "pxReporter.h"
#include "pxUnits.h"
#include "vtkPxOutputWindow.h"

#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkOutputWindow.h>
#include <vtkSphereSource.h>

#include <gtest/gtest.h>

#include <sstream>
#include <vector>

using namespace parallax;

TEST(Units, ExactConversions)
{
  EXPECT_DOUBLE_EQ(convertLength(1.0, LengthUnit::Inch, LengthUnit::Millimetre), 25.4);
  EXPECT_DOUBLE_EQ(convertLength(1.0, LengthUnit::Foot, LengthUnit::Inch), 12.0);
  EXPECT_DOUBLE_EQ(convertLength(65.0, LengthUnit::Millimetre, LengthUnit::Metre), 0.065);
  EXPECT_EQ(parseLengthUnit("cm"), LengthUnit::Centimetre);
  EXPECT_STREQ(lengthUnitSymbol(parseLengthUnit("meters")), "m");
  EXPECT_THROW(parseLengthUnit("furlong"), Error);
}

TEST(Error, MessageNamesSubjectAndReason)
{
  const Error e("scene.json", "at /nodes/0: bad");
  EXPECT_STREQ(e.what(), "scene.json: at /nodes/0: bad");
  EXPECT_EQ(e.subject(), "scene.json");
  EXPECT_EQ(e.reason(), "at /nodes/0: bad");
}

TEST(Reporter, StreamReporterFiltersBySeverity)
{
  std::ostringstream out;
  StreamReporter r(out, Severity::Warning);
  r.info("hidden");
  r.warning("shown");
  r.error("also shown");
  EXPECT_EQ(out.str(), "parallax: warning: shown\nparallax: error: also shown\n");
}

namespace
{
class Recorder : public Reporter
{
public:
  void message(Severity s, const std::string& text) override { Messages.emplace_back(s, text); }
  void progress(double f, const std::string&) override { Progress.push_back(f); }
  bool cancelled() const override { return CancelAfterFirst && !Progress.empty(); }
  std::vector<std::pair<Severity, std::string>> Messages;
  std::vector<double> Progress;
  bool CancelAfterFirst = false;
};
} // namespace

TEST(Reporter, OutputWindowRoutesVtkErrors)
{
  Recorder rec;
  vtkPxOutputWindow::Install(&rec);
  vtkNew<vtkSphereSource> object;
  vtkOutputWindow::GetInstance()->SetDisplayModeToAlways();
  vtkGenericWarningMacro("something odd");
  ASSERT_FALSE(rec.Messages.empty());
  EXPECT_EQ(rec.Messages.back().first, Severity::Warning);
  EXPECT_NE(rec.Messages.back().second.find("something odd"), std::string::npos);
  EXPECT_EQ(rec.Messages.size(), 1u) << "reported once, not by both vtkLogger and the window";
  // Direct vtkLogger messages (used inside some VTK readers) arrive too.
  vtkLogF(WARNING, "logged directly");
  ASSERT_EQ(rec.Messages.size(), 2u);
  EXPECT_NE(rec.Messages.back().second.find("logged directly"), std::string::npos);
  vtkPxOutputWindow::Install(nullptr);
}

TEST(AlgorithmMonitor, ForwardsProgressAndCancels)
{
  Recorder rec;
  vtkNew<vtkSphereSource> sphere;
  {
    AlgorithmMonitor monitor(sphere, &rec, "sphere");
    sphere->Update();
    EXPECT_FALSE(rec.Progress.empty());
    EXPECT_TRUE(monitor.errors().empty());
  }
  rec.Progress.clear();
  rec.CancelAfterFirst = true;
  sphere->Modified();
  AlgorithmMonitor monitor(sphere, &rec, "sphere");
  sphere->Update();
  EXPECT_TRUE(monitor.aborted());
}

TEST(AlgorithmMonitor, CleansVtkMessages)
{
  EXPECT_EQ(AlgorithmMonitor::cleanMessage(
              "ERROR: In /build/vtk/IO/XML/vtkXMLReader.cxx, line 521\nvtkXMLPolyDataReader "
              "(0x55d0): Error parsing XML in stream at line 1\n\n"),
    "Error parsing XML in stream at line 1");
}
