// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class vtkPxStereoPass
 * @brief Viewer-centred (head-tracked, off-axis) stereo rendering for one physical screen.
 *
 * For each eye the pass puts the renderer's camera at the eye, looking along the screen's
 * inward normal with the screen's up vector, installs the off-axis frustum of Kooima (2008)
 * with SetExplicitProjectionTransformMatrix, and delegates to VTK's standard steps
 * (vtkRenderStepsPass unless another delegate is set). Because the camera really sits at the
 * eye, lighting and flat-shading normals are right for the eye (VTK 9.1's own off-axis camera
 * gets both wrong). Navigation is a separate world-to-room transform (the camera's model
 * transform), so head tracking and moving through the scene compose.
 *
 * Compositing stays on the GPU: side-by-side and top-bottom through viewports; the anaglyphs,
 * row/column interlacing and checkerboard render the left eye into a texture, the right eye
 * straight into the target, and then one full-screen shader pass copies the left eye's share
 * (red only through the colour mask; the pattern's pixels; red-green needs both textures). (Colour
 * masks would save the textures for the anaglyph, but with them the red channel differed from the
 * left eye's image here, 193 vs 213 on the demo; the texture composite is exact, see
 * Stereo.CompositesAreMadeOfTheEyeImages.) Quad-buffer renders the eye the window's CrystalEyes
 * stereo asks for; without a stereo visual it falls back to red-cyan anaglyph and says so
 * (GetEffectiveMode, a warning).
 */
#ifndef vtkPxStereoPass_h
#define vtkPxStereoPass_h

#include "ParallaxRenderingModule.h"
#include "vtkImageProcessingPass.h"

#include "pxStereoMode.h" // for parallax::StereoMode

#include <memory> // for std::unique_ptr

class vtkMatrix4x4;
class vtkRenderPass;
namespace parallax
{
struct Screen;
struct HeadPose;
}

class PARALLAXRENDERING_EXPORT vtkPxStereoPass : public vtkImageProcessingPass
{
public:
  static vtkPxStereoPass* New();
  vtkTypeMacro(vtkPxStereoPass, vtkImageProcessingPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The physical screen this pass renders for (default: a 0.52 x 0.32 m monitor at z = 0). */
  void SetScreen(const parallax::Screen& screen);
  /** The tracked head (default: 0.6 m in front of the default screen). */
  void SetHeadPose(const parallax::HeadPose& head);
  ///@{
  /** Interpupillary distance in metres (default 0.064). */
  void SetIpd(double ipd);
  double GetIpd() const;
  ///@}
  /** Near and far clipping distances from the eye in metres (default 0.05 and 100). */
  void SetClippingDistances(double nearDistance, double farDistance);
  ///@{
  /** The stereo mode (default Mono). */
  void SetStereoMode(parallax::StereoMode mode);
  parallax::StereoMode GetStereoMode() const;
  ///@}
  /** The mode the last Render used (QuadBuffer may have fallen back). */
  parallax::StereoMode GetEffectiveMode() const;
  /** World (scene) to room transform; nullptr means identity (default). */
  void SetNavigation(vtkMatrix4x4* worldToRoom);
  /** False when the eye was on or behind the screen plane in the last Render (nothing drawn). */
  bool GetLastRenderValid() const;

  ///@{
  /**
   * Plugins/#9: a pass drawn for each eye instead of the scene's plain steps, such as a named
   * pass of parallax::RenderPassRegistry (a post-processing effect). Build it around
   * GetEyeScenePass(): that pass draws the scene's steps from the eye with its off-axis
   * frustum even where the effect renders through a copy of the camera
   * (vtkImageProcessingPass::RenderDelegate, which drops the explicit projection in VTK 9.1)
   * or into a larger framebuffer (the frustum is widened to match). nullptr (default): the
   * scene's steps alone.
   */
  void SetEyePass(vtkRenderPass* pass);
  vtkRenderPass* GetEyePass() const;
  vtkRenderPass* GetEyeScenePass() const;
  ///@}

  /**
   * The line of sight through a point of the image, in world (scene) coordinates: from the
   * eye that drew it through the point on the physical screen, mapped back through the
   * navigation. (u, v) are the point's coordinates in [0, 1] across the renderer's viewport,
   * from its lower left corner. Side-by-side and top-bottom pick the half's eye; modes that
   * overlay both eyes (anaglyphs, interlacing, quad-buffer) use the centre eye, where the
   * viewer sees the fused image. False when that eye is on or behind the screen.
   */
  bool GetPickRay(double u, double v, double origin[3], double direction[3]) const;

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

protected:
  vtkPxStereoPass();
  ~vtkPxStereoPass() override;

private:
  vtkPxStereoPass(const vtkPxStereoPass&) = delete;
  void operator=(const vtkPxStereoPass&) = delete;

  struct Internals;
  std::unique_ptr<Internals> P;
};

#endif
