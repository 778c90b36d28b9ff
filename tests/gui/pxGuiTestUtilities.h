// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxGuiTestUtilities_h
#define pxGuiTestUtilities_h

#include "pxScene.h"

#include <QImage>
#include <QString>

#include <memory>

namespace parallax
{
namespace gui
{
class MainWindow;

namespace test
{
/** A shown main window (900x650), exposed on the X server. */
std::unique_ptr<MainWindow> makeWindow();
/** makeWindow() with the demo scene opened; fails the test if it does not open cleanly. */
std::unique_ptr<MainWindow> makeDemoWindow();
/** The 3D view's current frame (rendered now). */
QImage frame(MainWindow& window);
/** The same frame with every scene actor hidden (the background alone); the scene is restored. */
QImage backgroundFrame(MainWindow& window);
/** Pixels whose colour differs by more than tolerance in any channel. */
long long differingPixels(const QImage& a, const QImage& b, int tolerance = 12);
int distinctColors(const QImage& image);
/** The first node with this name (depth first), or NoNode. */
NodeId findNode(const Scene& scene, const std::string& name);
/** Open one file, wait for it, and select the node named after the file. Fails the test (and
 * returns NoNode) when the file reports errors, does not finish loading or adds no such node. */
NodeId openAndSelect(MainWindow& window, const QString& path);
/** Write a sphere (vtkSphereSource) as XML PolyData. */
void writeSphere(const QString& path, const Vec3& center, double radius);
/** Write bytes to a file. */
void writeBytes(const QString& path, const QByteArray& bytes);
/** Folder for files a person may want to look at after the run (whole-window grabs). */
QString outputDir();
} // namespace test
} // namespace gui
} // namespace parallax

#endif
