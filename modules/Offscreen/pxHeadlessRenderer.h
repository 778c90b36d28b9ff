// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxHeadlessRenderer_h
#define pxHeadlessRenderer_h

#include "pxScene.h"
#include "pxSceneRenderer.h"

#include <vtkSmartPointer.h>

#include <optional>
#include <string>

class vtkImageData;

namespace parallax
{
class Reporter;

/** What `parallax render` can change about a scene's view. */
struct RenderOptions
{
  int Width = 1280;
  int Height = 720;
  /** A named view; without one, the scene's camera (or the default view). */
  std::optional<CameraPreset> Preset;
  std::optional<Vec3> Position;
  std::optional<Vec3> FocalPoint;
  std::optional<Vec3> ViewUp;
  std::optional<double> ViewAngle;
  double Zoom = 1.0;
  /** Fail when an object of the scene cannot be loaded (else render the rest and warn). */
  bool Strict = true;
};

/**
 * Renders scenes to images on an OSMesa context, with no display server (the CLI's
 * `render`, the rendering tests, the benchmarks). One renderer can render many frames.
 */
class HeadlessRenderer
{
public:
  explicit HeadlessRenderer(Reporter* reporter = nullptr);
  ~HeadlessRenderer();
  HeadlessRenderer(const HeadlessRenderer&) = delete;
  HeadlessRenderer& operator=(const HeadlessRenderer&) = delete;

  /** Render scene; throws parallax::Error (a failed object, in strict mode). */
  vtkSmartPointer<vtkImageData> render(const Scene& scene, const RenderOptions& options);
  /** Milliseconds the last render() spent in vtkRenderWindow::Render (scene set-up excluded). */
  double lastFrameMilliseconds() const { return this->FrameMs; }

  /** Write an RGB(A) image as PNG, atomically (a failed write keeps the old file). */
  static void writePng(vtkImageData* image, const std::string& path);

private:
  struct Impl;
  Impl* P;
  double FrameMs = 0.0;
};
} // namespace parallax

#endif
