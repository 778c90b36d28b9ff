// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxGeoImport.h"

#include "pxError.h"
#include "pxGeoReader.h"
#include "pxMainWindow.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QMessageBox>

#include <vtkPolyData.h>

#include <sstream>

namespace parallax
{
namespace gui
{
bool GeoImport::import(MainWindow& window,
  const QString& input,
  const QString& origin,
  const QString& output,
  QString* why)
{
  try
  {
    const GeoData data = GeoData::read(input.toStdString());
    const GeoFrame frame = origin.trimmed().isEmpty()
                             ? data.defaultFrame()
                             : GeoFrame(GeoFrame::parse(origin.toStdString(), "origin"));
    vtkSmartPointer<vtkPolyData> poly = data.toLocal(frame);
    GeoData::writeVtp(poly, output.toStdString());
  }
  catch (const Error& e)
  {
    if (why)
    {
      *why = QString::fromStdString(e.what());
    }
    return false;
  }
  window.openFiles({ output });
  return true;
}

void GeoImport::run(MainWindow& window)
{
  const QString input = QFileDialog::getOpenFileName(&window,
    QObject::tr("Import geo-referenced data"),
    QString(),
    QObject::tr("Geo data (*.gpx *.geojson *.json *.csv *.dem *.gtx *.tif *.tiff);;All (*)"));
  if (input.isEmpty())
  {
    return;
  }
  QString suggestion;
  try
  {
    const GeoData data = GeoData::read(input.toStdString());
    const GeoFrame frame = data.defaultFrame();
    const GeoPoint o = frame.origin();
    std::ostringstream text;
    text.precision(10);
    text << o.Lat << "," << o.Lon << "," << o.Height;
    suggestion = QString::fromStdString(text.str());
  }
  catch (const Error& e)
  {
    QMessageBox::warning(&window, QObject::tr("Import"), QString::fromStdString(e.what()));
    return;
  }
  bool ok = false;
  const QString origin = QInputDialog::getText(&window,
    QObject::tr("Origin"),
    QObject::tr("Origin of the east-north-up frame: latitude, longitude (degrees), height "
                "above the WGS84 ellipsoid (metres)"),
    QLineEdit::Normal,
    suggestion,
    &ok);
  if (!ok)
  {
    return;
  }
  const QFileInfo info(input);
  const QString output = QFileDialog::getSaveFileName(&window,
    QObject::tr("Save the converted data"),
    info.dir().filePath(info.completeBaseName() + ".enu.vtp"),
    QObject::tr("VTK XML poly data (*.vtp)"));
  if (output.isEmpty())
  {
    return;
  }
  QString why;
  if (!import(window, input, origin, output, &why))
  {
    QMessageBox::warning(&window, QObject::tr("Import"), why);
  }
}
} // namespace gui
} // namespace parallax
