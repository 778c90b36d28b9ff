// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef vtkExamplePosterizePass_h
#define vtkExamplePosterizePass_h

#include <vtkImageProcessingPass.h>

class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkTextureObject;

/**
 * A post-processing render pass with its own fragment shader: the delegate's image is
 * rendered into a texture and drawn back with every colour channel rounded to one of Levels
 * evenly spaced values, c' = round(c (Levels - 1)) / (Levels - 1) (a toon / posterise look).
 */
class vtkExamplePosterizePass : public vtkImageProcessingPass
{
public:
  static vtkExamplePosterizePass* New();
  vtkTypeMacro(vtkExamplePosterizePass, vtkImageProcessingPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Values per channel, 2..256 (default 4). */
  vtkSetClampMacro(Levels, int, 2, 256);
  vtkGetMacro(Levels, int);

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

protected:
  vtkExamplePosterizePass() = default;
  ~vtkExamplePosterizePass() override;

private:
  vtkExamplePosterizePass(const vtkExamplePosterizePass&) = delete;
  void operator=(const vtkExamplePosterizePass&) = delete;

  int Levels = 4;
  vtkOpenGLFramebufferObject* FrameBuffer = nullptr;
  vtkTextureObject* Colour = nullptr;
  vtkOpenGLQuadHelper* Quad = nullptr;
};

#endif
