// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxGuiTestUtilities.h"

#include "pxMainWindow.h"
#include "pxRenderView.h"
#include "pxSelectionHighlight.h"

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSet>
#include <QTest>

#include <vtkActor.h>
#include <vtkNew.h>
#include <vtkSphereSource.h>
#include <vtkXMLPolyDataWriter.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <map>

namespace parallax
{
namespace gui
{
namespace test
{
std::unique_ptr<MainWindow> makeWindow()
{
  auto window = std::make_unique<MainWindow>();
  window->resize(900, 650);
  window->show();
  EXPECT_TRUE(QTest::qWaitForWindowExposed(window.get(), 10000)) << "window never exposed";
  QApplication::processEvents();
  return window;
}

std::unique_ptr<MainWindow> makeDemoWindow()
{
  auto window = makeWindow();
  window->openStartupFiles({});
  EXPECT_TRUE(window->waitUntilIdle(60000)) << "the demo scene did not finish loading";
  EXPECT_TRUE(window->errors().isEmpty())
    << "errors opening the demo: " << window->errors().join("\n").toStdString();
  EXPECT_GT(window->document().scene().size(), 3u) << "the demo scene is (nearly) empty";
  return window;
}

QImage frame(MainWindow& window)
{
  QApplication::processEvents();
  return window.view().grabFrame();
}

QImage backgroundFrame(MainWindow& window)
{
  const Scene& scene = window.document().scene();
  std::map<vtkActor*, int> visibility;
  for (NodeId id : scene.depthFirst())
  {
    if (vtkActor* actor = window.sceneRenderer().actor(id))
    {
      visibility[actor] = actor->GetVisibility();
      actor->VisibilityOff();
    }
  }
  const bool highlighted = window.highlight().isShown();
  window.highlight().hide();
  QImage image = window.view().grabFrame();
  for (const auto& [actor, visible] : visibility)
  {
    actor->SetVisibility(visible);
  }
  if (highlighted)
  {
    window.selectNode(window.selectedNode()); // puts the highlight back
  }
  window.view().render();
  return image;
}

long long differingPixels(const QImage& a, const QImage& b, int tolerance)
{
  if (a.size() != b.size())
  {
    return static_cast<long long>(std::max(a.width() * a.height(), b.width() * b.height()));
  }
  const QImage ca = a.convertToFormat(QImage::Format_RGB32);
  const QImage cb = b.convertToFormat(QImage::Format_RGB32);
  long long count = 0;
  for (int y = 0; y < ca.height(); ++y)
  {
    const auto* ra = reinterpret_cast<const QRgb*>(ca.constScanLine(y));
    const auto* rb = reinterpret_cast<const QRgb*>(cb.constScanLine(y));
    for (int x = 0; x < ca.width(); ++x)
    {
      if (std::abs(qRed(ra[x]) - qRed(rb[x])) > tolerance ||
          std::abs(qGreen(ra[x]) - qGreen(rb[x])) > tolerance ||
          std::abs(qBlue(ra[x]) - qBlue(rb[x])) > tolerance)
      {
        ++count;
      }
    }
  }
  return count;
}

int distinctColors(const QImage& image)
{
  const QImage c = image.convertToFormat(QImage::Format_RGB32);
  QSet<QRgb> colors;
  for (int y = 0; y < c.height(); ++y)
  {
    const auto* row = reinterpret_cast<const QRgb*>(c.constScanLine(y));
    for (int x = 0; x < c.width(); ++x)
    {
      colors.insert(row[x]);
    }
  }
  return colors.size();
}

NodeId findNode(const Scene& scene, const std::string& name)
{
  for (NodeId id : scene.depthFirst())
  {
    if (scene.at(id).Name == name)
    {
      return id;
    }
  }
  return NoNode;
}

NodeId openAndSelect(MainWindow& window, const QString& path)
{
  window.openFiles({ path });
  if (!window.waitUntilIdle())
  {
    ADD_FAILURE() << path.toStdString() << " did not finish loading";
    return NoNode;
  }
  if (!window.errors().isEmpty())
  {
    ADD_FAILURE() << "errors opening " << path.toStdString() << ": "
                  << window.errors().join("; ").toStdString();
    return NoNode;
  }
  const std::string name = QFileInfo(path).fileName().toStdString();
  const NodeId id = findNode(window.document().scene(), name);
  if (id == NoNode)
  {
    ADD_FAILURE() << "no node named " << name << " after opening " << path.toStdString();
    return NoNode;
  }
  window.selectNode(id);
  return id;
}

void writeSphere(const QString& path, const Vec3& center, double radius)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(center[0], center[1], center[2]);
  sphere->SetRadius(radius);
  sphere->SetThetaResolution(32);
  sphere->SetPhiResolution(16);
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputConnection(sphere->GetOutputPort());
  writer->SetFileName(path.toLocal8Bit().constData());
  ASSERT_EQ(writer->Write(), 1) << "cannot write " << path.toStdString();
}

void writeBytes(const QString& path, const QByteArray& bytes)
{
  QFile file(path);
  ASSERT_TRUE(file.open(QIODevice::WriteOnly)) << path.toStdString();
  ASSERT_EQ(file.write(bytes), bytes.size());
}

QString outputDir()
{
#ifdef PARALLAX_GUI_TEST_OUTPUT_DIR
  QString dir = QString::fromUtf8(PARALLAX_GUI_TEST_OUTPUT_DIR);
#else
  QString dir = QDir::tempPath() + "/parallax-gui-tests";
#endif
  QDir().mkpath(dir);
  return dir;
}
} // namespace test
} // namespace gui
} // namespace parallax
