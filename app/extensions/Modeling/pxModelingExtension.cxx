// SPDX-License-Identifier: GPL-3.0-or-later
// The desktop app's modeling part: Tools > Boolean operation... (CSG of two scene objects) and
// Edit > Add > Utah teapot (Bezier patches) / Implicit shape...
#include "pxGuiExtension.h"
#include "pxMainWindow.h"
#include "pxModelingActions.h"
#include "pxModelingRegistration.h"
#include "pxSceneDocument.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QInputDialog>
#include <QMenu>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QSpinBox>
#include <QVBoxLayout>

#include <memory>

namespace parallax
{
namespace gui
{
namespace
{
const char* ExampleShape = R"({
  "op": "smooth_union", "blend": 0.3,
  "children": [
    {"primitive": "sphere", "center": [0, 0, 0], "radius": 0.6},
    {"primitive": "torus", "center": [0, 0, 0], "major": 0.8, "minor": 0.2}
  ]
})";

/** Two combo boxes of the scene's objects and the operation. */
class BooleanDialog : public QDialog
{
public:
  BooleanDialog(MainWindow& window)
    : QDialog(&window)
  {
    this->setObjectName("ModelingBooleanDialog");
    this->setWindowTitle(tr("Boolean operation"));
    auto* form = new QFormLayout;
    this->First = new QComboBox(this);
    this->First->setObjectName("first");
    this->Second = new QComboBox(this);
    this->Second->setObjectName("second");
    this->Operation = new QComboBox(this);
    this->Operation->setObjectName("operation");
    this->Operation->addItems({ "union", "intersection", "difference" });
    const Scene& scene = window.document().scene();
    for (NodeId id : scene.depthFirst())
    {
      const Node& node = scene.at(id);
      if (node.Object.Type != ObjectSpec::Kind::None)
      {
        const QString label =
          QString::fromStdString(node.Name + "  (" + node.Object.describe() + ")");
        this->First->addItem(label, QVariant::fromValue<qulonglong>(id));
        this->Second->addItem(label, QVariant::fromValue<qulonglong>(id));
      }
    }
    // Preselect the selected node as A and another object as B.
    const int selected =
      this->First->findData(QVariant::fromValue<qulonglong>(window.selectedNode()));
    if (selected >= 0)
    {
      this->First->setCurrentIndex(selected);
    }
    if (this->Second->count() > 1)
    {
      this->Second->setCurrentIndex(this->First->currentIndex() == 0 ? 1 : 0);
    }
    form->addRow(tr("Object A"), this->First);
    form->addRow(tr("Operation"), this->Operation);
    form->addRow(tr("Object B"), this->Second);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(buttons);
  }

  NodeId first() const { return this->First->currentData().toULongLong(); }
  NodeId second() const { return this->Second->currentData().toULongLong(); }
  QString operation() const { return this->Operation->currentText(); }

private:
  QComboBox* First;
  QComboBox* Second;
  QComboBox* Operation;
};

class ModelingExtension : public GuiExtension
{
public:
  QString name() const override { return QStringLiteral("Modeling"); }

  void install(MainWindow& window) override
  {
    registerModelingExtensions(); // filters, sources and "csg" objects before any scene loads
    this->Actions = std::make_unique<ModelingActions>(window);
    ModelingActions* actions = this->Actions.get();

    QAction* csg = window.toolsMenu()->addAction(QObject::tr("Boolean operation..."));
    csg->setObjectName("actionModelingBoolean");
    QObject::connect(csg,
      &QAction::triggered,
      &window,
      [&window, actions]
      {
        BooleanDialog dialog(window);
        if (dialog.exec() != QDialog::Accepted)
        {
          return;
        }
        QString error;
        if (actions->booleanOfNodes(dialog.first(), dialog.second(), dialog.operation(), &error) ==
            NoNode)
        {
          QMessageBox::warning(&window, QObject::tr("Boolean operation"), error);
        }
      });

    QAction* teapot = window.addMenu()->addAction(QObject::tr("Utah teapot (Bezier patches)..."));
    teapot->setObjectName("actionAddTeapot");
    QObject::connect(teapot,
      &QAction::triggered,
      &window,
      [&window, actions]
      {
        bool ok = false;
        const int resolution = QInputDialog::getInt(&window,
          QObject::tr("Utah teapot"),
          QObject::tr("Quads per patch side:"),
          12,
          1,
          256,
          1,
          &ok);
        QString error;
        if (ok && actions->addTeapot(resolution, &error) == NoNode)
        {
          QMessageBox::warning(&window, QObject::tr("Utah teapot"), error);
        }
      });

    QAction* implicit = window.addMenu()->addAction(QObject::tr("Implicit shape..."));
    implicit->setObjectName("actionAddImplicitShape");
    QObject::connect(implicit,
      &QAction::triggered,
      &window,
      [&window, actions]
      {
        QDialog dialog(&window);
        dialog.setWindowTitle(QObject::tr("Implicit shape"));
        auto* text = new QPlainTextEdit(QString::fromUtf8(ExampleShape), &dialog);
        auto* resolution = new QSpinBox(&dialog);
        resolution->setRange(8, 512);
        resolution->setValue(64);
        auto* form = new QFormLayout;
        form->addRow(QObject::tr("Grid cells"), resolution);
        auto* buttons =
          new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
        QObject::connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
        QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
        auto* layout = new QVBoxLayout(&dialog);
        layout->addWidget(text);
        layout->addLayout(form);
        layout->addWidget(buttons);
        dialog.resize(520, 360);
        if (dialog.exec() != QDialog::Accepted)
        {
          return;
        }
        QString error;
        if (actions->addImplicit(text->toPlainText(), resolution->value(), &error) == NoNode)
        {
          QMessageBox::warning(&window, QObject::tr("Implicit shape"), error);
        }
      });
  }

  ModelingActions* actions() const { return this->Actions.get(); }

private:
  std::unique_ptr<ModelingActions> Actions;
};
} // namespace

std::unique_ptr<GuiExtension> createGuiExtension_Modeling()
{
  return std::make_unique<ModelingExtension>();
}
} // namespace gui
} // namespace parallax
