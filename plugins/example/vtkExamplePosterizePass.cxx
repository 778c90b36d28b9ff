// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkExamplePosterizePass.h"

#include <vtkObjectFactory.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLQuadHelper.h>
#include <vtkOpenGLRenderUtilities.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkRenderState.h>
#include <vtkRenderer.h>
#include <vtkShaderProgram.h>
#include <vtkTextureObject.h>

#include <string>

vtkStandardNewMacro(vtkExamplePosterizePass);

vtkExamplePosterizePass::~vtkExamplePosterizePass()
{
  // Normally released by ReleaseGraphicsResources() while the context exists.
  delete this->Quad;
  if (this->FrameBuffer)
  {
    this->FrameBuffer->Delete();
  }
  if (this->Colour)
  {
    this->Colour->Delete();
  }
}

void vtkExamplePosterizePass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Levels: " << this->Levels << "\n";
}

void vtkExamplePosterizePass::Render(const vtkRenderState* s)
{
  this->NumberOfRenderedProps = 0;
  if (!this->DelegatePass)
  {
    vtkWarningMacro("no delegate pass: nothing to posterise");
    return;
  }
  vtkRenderer* renderer = s->GetRenderer();
  auto* window = static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow());
  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depth(state, GL_DEPTH_TEST);

  int x = 0, y = 0, w = 0, h = 0;
  renderer->GetTiledSizeAndOrigin(&w, &h, &x, &y);

  // 1. The scene (the delegate) into an 8-bit RGBA texture.
  if (!this->Colour)
  {
    this->Colour = vtkTextureObject::New();
    this->Colour->SetContext(window);
    this->Colour->SetMinificationFilter(vtkTextureObject::Nearest);
    this->Colour->SetMagnificationFilter(vtkTextureObject::Nearest);
    this->Colour->Allocate2D(w, h, 4, VTK_UNSIGNED_CHAR);
  }
  this->Colour->Resize(w, h);
  if (!this->FrameBuffer)
  {
    this->FrameBuffer = vtkOpenGLFramebufferObject::New();
    this->FrameBuffer->SetContext(window);
  }
  state->PushFramebufferBindings();
  this->RenderDelegate(s, w, h, w, h, this->FrameBuffer, this->Colour);
  state->PopFramebufferBindings();
  this->NumberOfRenderedProps = this->DelegatePass->GetNumberOfRenderedProps();

  // 2. A full-screen quad whose fragment shader rounds each channel.
  if (!this->Quad)
  {
    std::string fs = vtkOpenGLRenderUtilities::GetFullScreenQuadFragmentShaderTemplate();
    vtkShaderProgram::Substitute(fs,
      "//VTK::FSQ::Decl",
      "uniform sampler2D source;\n"
      "uniform float steps;\n");
    vtkShaderProgram::Substitute(fs,
      "//VTK::FSQ::Impl",
      "  vec4 c = texture2D(source, texCoord);\n"
      "  gl_FragData[0] = vec4(floor(c.rgb * steps + 0.5) / steps, 1.0);\n");
    this->Quad = new vtkOpenGLQuadHelper(
      window, vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(), fs.c_str(), "");
  }
  else
  {
    window->GetShaderCache()->ReadyShaderProgram(this->Quad->Program);
  }
  if (!this->Quad->Program || !this->Quad->Program->GetCompiled())
  {
    vtkErrorMacro("the posterise shader did not compile");
    return;
  }
  this->Colour->Activate();
  this->Quad->Program->SetUniformi("source", this->Colour->GetTextureUnit());
  this->Quad->Program->SetUniformf("steps", static_cast<float>(this->Levels - 1));
  state->vtkglDisable(GL_BLEND);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglViewport(x, y, w, h);
  state->vtkglScissor(x, y, w, h);
  this->Quad->Render();
  this->Colour->Deactivate();
}

void vtkExamplePosterizePass::ReleaseGraphicsResources(vtkWindow* w)
{
  this->Superclass::ReleaseGraphicsResources(w);
  delete this->Quad;
  this->Quad = nullptr;
  if (this->FrameBuffer)
  {
    this->FrameBuffer->Delete();
    this->FrameBuffer = nullptr;
  }
  if (this->Colour)
  {
    this->Colour->ReleaseGraphicsResources(w);
    this->Colour->Delete();
    this->Colour = nullptr;
  }
}
