// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxAboutDialog_h
#define pxAboutDialog_h

#include <QDialog>

namespace parallax
{
namespace gui
{
/**
 * Help > About: name, version, licence (GPL-3.0-or-later), the VTK and Qt versions in use,
 * and the credits of the bundled data (data/README.md, found with parallax::findDataFile).
 */
class AboutDialog : public QDialog
{
  Q_OBJECT

public:
  explicit AboutDialog(QWidget* parent = nullptr);
  ~AboutDialog() override;

  /** The credits text shown (the README's Markdown, or why it could not be read). */
  static QString creditsText();
};
} // namespace gui
} // namespace parallax

#endif
