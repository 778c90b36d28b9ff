// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxShadingComparison_h
#define pxShadingComparison_h

#include "pxScene.h"
#include "pxShadingModel.h"

#include <QDialog>

#include <array>
#include <memory>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;
class QVTKOpenGLNativeWidget;
class vtkCamera;
class vtkGenericOpenGLRenderWindow;
class vtkImageData;
class vtkRenderer;

namespace parallax
{
class GeometryCache;
class Reporter;
class SceneRenderer;

namespace gui
{
/**
 * View > Shading Comparison: four synchronised viewports (flat, true Gouraud, Phong, the
 * seed's hybrid) of the same scene, one camera and the same lights, with difference heat maps
 * of Gouraud, hybrid and flat against Phong, the share of back-facing (culled) triangles for
 * the current eye, controls for the reflection model (ka, kd, ks, n) and the seed's demos: a
 * coarse sphere whose highlight falls inside a polygon, and a low-poly cylinder with Mach
 * bands, at a chosen resolution.
 */
class ShadingComparison : public QDialog
{
  Q_OBJECT

public:
  ShadingComparison(const Scene& scene,
    GeometryCache& cache,
    Reporter* reporter,
    QWidget* parent = nullptr);
  ~ShadingComparison() override;

  enum class Subject
  {
    CurrentScene,
    CoarseSphere,
    LowPolyCylinder
  };
  void setSubject(Subject subject);
  void setResolution(int resolution);
  /** Render the four viewports and update the heat maps and the statistics. */
  void refresh();

  /** The rendered image of one viewport (tests). */
  vtkSmartPointer<vtkImageData> viewport(ShadingModel model) const;
  /** Mean absolute difference (grey levels) of a viewport against Phong. */
  double differenceToPhong(ShadingModel model) const;
  /** Back-facing triangles / all triangles for the current eye. */
  double culledFraction() const { return this->Culled; }
  vtkRenderer* renderer(ShadingModel model) const;
  vtkCamera* camera() const;

private:
  void rebuild();
  void applyMaterial();
  void updateStatistics();

  Scene Source;
  Scene Shown;
  GeometryCache& Cache;
  Reporter* Target;
  Subject What = Subject::CurrentScene;
  QVTKOpenGLNativeWidget* Widget = nullptr;
  vtkGenericOpenGLRenderWindow* Window = nullptr;
  std::array<vtkRenderer*, 4> Renderers{};
  std::array<std::unique_ptr<SceneRenderer>, 4> Scenes;
  std::array<QLabel*, 3> HeatMaps{};
  QLabel* Statistics = nullptr;
  QComboBox* SubjectBox = nullptr;
  QSpinBox* Resolution = nullptr;
  QDoubleSpinBox* Ambient = nullptr;
  QDoubleSpinBox* Diffuse = nullptr;
  QDoubleSpinBox* Specular = nullptr;
  QDoubleSpinBox* Power = nullptr;
  double Culled = 0.0;
  long long Triangles = 0;
};
} // namespace gui
} // namespace parallax

#endif
