// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxHeadlessRenderer_h
#define pxHeadlessRenderer_h

#include "pxDisplayConfiguration.h"
#include "pxHeadPose.h"
#include "pxScene.h"
#include "pxSceneRenderer.h"
#include "pxStereoMode.h"

#include <vtkSmartPointer.h>

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

class vtkImageData;
class vtkRenderer;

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
  /** Flat shading (one normal per polygon, VTK_FLAT) instead of per-pixel Phong. */
  bool FlatShading = false;
  /** GPU shading model (flat, gouraud, phong, hybrid; see pxShadingModel.h); "" = the scene's. */
  std::string Shading;
  /** Backface culling (the lecture's II.3) for every object. */
  bool BackfaceCulling = false;
  /** Plugins/#9 hook: a named render pass of RenderPassRegistry ("" = none). */
  std::string Pass;

  /**
   * Dataset exploration (carried out by the render extension, see setRenderExtension):
   * colour every object that has it by this array, "[point:|cell:]NAME[:COMPONENT]".
   */
  std::string ColorBy;
  /** Colour map preset for ColorBy, volumes and slices (empty: viridis). */
  std::string ColorMap;
  /** Custom colour range (else the data's) and a log10 scale. */
  std::optional<std::array<double, 2>> ColorRange;
  bool LogScale = false;
  /** A scalar bar for ColorBy. */
  bool ScalarBar = true;
  /** Volume-render image data; VolumePreset "" or "auto" picks one from the data range. */
  bool Volume = false;
  std::string VolumePreset;
  /** Axis-aligned slices of image data, "x|y|z:POSITION" in world units. */
  std::vector<std::string> Slices;
  bool hasExploration() const { return !ColorBy.empty() || Volume || !Slices.empty(); }
};

/**
 * Adds what RenderOptions' exploration fields ask for to a staged render (after the scene's
 * actors are in renderer, before the camera is set). The module that implements them
 * (Parallax::Exploration, not linked into the renderer) installs it at start-up; without one,
 * render() fails with a clear error when those fields are set.
 */
using RenderExtension = std::function<void(vtkRenderer* renderer,
  const SceneRenderer& staged,
  const Scene& scene,
  const RenderOptions& options,
  Reporter* reporter)>;
/** Install (or, with an empty function, remove) the render extension. */
void setRenderExtension(RenderExtension extension);
bool hasRenderExtension();

/** Viewer-centred rendering for the screens of a display configuration. */
struct ViewerOptions
{
  DisplayConfiguration Display;
  HeadPose Head;
  StereoMode Mode = StereoMode::Mono;
  /** Per-eye image size; 0 x 0 = each screen's own pixels. */
  int EyeWidth = 0;
  int EyeHeight = 0;
  /**
   * Scale and move the scene so that its bounding sphere sits at the centre of the screens
   * with a radius of 0.4 times the smallest screen side (default). Off: scene units are
   * metres in the room (world = room).
   */
  bool FitToDisplay = true;
  bool Strict = true;
  /** Plugins/#9 hook: a named render pass of RenderPassRegistry for each eye ("" = none). */
  std::string Pass;
};

/** One screen's image, or why the screen was skipped. */
struct ScreenImage
{
  std::string Screen;
  vtkSmartPointer<vtkImageData> Image;
  std::string Skipped;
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
  /** One image per screen, rendered by vtkPxStereoPass from the tracked head's eyes. */
  std::vector<ScreenImage> renderViewerCentred(const Scene& scene, const ViewerOptions& options);
  /** The screens' images in a grid (ceil(sqrt(n)) columns), black where a screen was skipped. */
  static vtkSmartPointer<vtkImageData> tile(const std::vector<ScreenImage>& images);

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
