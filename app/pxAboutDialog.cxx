// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxAboutDialog.h"

#include "pxError.h"
#include "pxResources.h"

#include <QDialogButtonBox>
#include <QFile>
#include <QLabel>
#include <QTextBrowser>
#include <QVBoxLayout>

#include <vtkVersion.h>

namespace parallax
{
namespace gui
{
QString AboutDialog::creditsText()
{
  try
  {
    const QString path = QString::fromStdString(parallax::findDataFile("README.md"));
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text))
    {
      return tr("The credits file %1 cannot be read: %2").arg(path, file.errorString());
    }
    return QString::fromUtf8(file.readAll());
  }
  catch (const parallax::Error& e)
  {
    return tr("The credits of the bundled data are not available (%1).")
      .arg(QString::fromStdString(e.what()));
  }
}

AboutDialog::AboutDialog(QWidget* parent)
  : QDialog(parent)
{
  this->setObjectName("AboutDialog");
  this->setWindowTitle(tr("About Parallax"));
  auto* header = new QLabel(this);
  header->setTextFormat(Qt::RichText);
  header->setOpenExternalLinks(true);
  header->setText(tr("<h2>Parallax %1</h2>"
                     "<p>A VTK-based virtual-reality visualisation workbench.</p>"
                     "<p>Licence: GNU General Public License, version 3 or later "
                     "(GPL-3.0-or-later). This program comes with ABSOLUTELY NO WARRANTY.</p>"
                     "<p>Built with VTK %2 and Qt %3 (running on Qt %4).</p>"
                     "<h3>Credits of the bundled data</h3>")
                    .arg(QString::fromLatin1(parallax::version()),
                      QString::fromLatin1(vtkVersion::GetVTKVersion()),
                      QString::fromLatin1(QT_VERSION_STR),
                      QString::fromLatin1(qVersion())));
  auto* credits = new QTextBrowser(this);
  credits->setObjectName("Credits");
  credits->setOpenExternalLinks(true);
  credits->setMarkdown(creditsText());
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(header);
  layout->addWidget(credits, 1);
  layout->addWidget(buttons);
  this->resize(620, 520);
}

AboutDialog::~AboutDialog() = default;
} // namespace gui
} // namespace parallax
