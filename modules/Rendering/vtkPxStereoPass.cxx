// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkPxStereoPass.h"

#include "pxError.h"
#include "pxHeadPose.h"
#include "pxOffAxisProjection.h"

#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLQuadHelper.h>
#include <vtkOpenGLRenderUtilities.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkRenderState.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderer.h>
#include <vtkShaderProgram.h>
#include <vtkSmartPointer.h>
#include <vtkTextureObject.h>

#include <array>
#include <cmath>

using parallax::Eye;
using parallax::StereoMode;

namespace
{
// Index of the composite shader branch for the modes that need both eye textures.
int compositeCode(StereoMode m)
{
  switch (m)
  {
    case StereoMode::AnaglyphRedGreen:
      return 0;
    case StereoMode::AnaglyphRedCyan:
      return 4;
    case StereoMode::RowInterlaced:
      return 1;
    case StereoMode::ColumnInterlaced:
      return 2;
    default:
      return 3; // checkerboard
  }
}

/** Saved camera state, restored after the eyes are rendered. */
struct CameraState
{
  explicit CameraState(vtkCamera* c)
    : Camera(c)
  {
    c->GetPosition(this->Position.data());
    c->GetFocalPoint(this->Focal.data());
    c->GetViewUp(this->Up.data());
    this->UseExplicit = c->GetUseExplicitProjectionTransformMatrix();
    if (c->GetExplicitProjectionTransformMatrix())
    {
      this->Explicit->DeepCopy(c->GetExplicitProjectionTransformMatrix());
      this->HadExplicit = true;
    }
    if (c->GetModelTransformMatrix())
    {
      this->Model->DeepCopy(c->GetModelTransformMatrix());
    }
  }
  ~CameraState()
  {
    this->Camera->SetPosition(this->Position.data());
    this->Camera->SetFocalPoint(this->Focal.data());
    this->Camera->SetViewUp(this->Up.data());
    this->Camera->SetUseExplicitProjectionTransformMatrix(this->UseExplicit);
    if (this->HadExplicit)
    {
      this->Camera->SetExplicitProjectionTransformMatrix(this->Explicit);
    }
    this->Camera->SetModelTransformMatrix(this->Model);
  }
  CameraState(const CameraState&) = delete;
  CameraState& operator=(const CameraState&) = delete;

  vtkCamera* Camera;
  std::array<double, 3> Position{}, Focal{}, Up{};
  bool UseExplicit = false;
  bool HadExplicit = false;
  vtkNew<vtkMatrix4x4> Explicit;
  vtkNew<vtkMatrix4x4> Model;
};

const char* compositeShader = R"(
  vec4 l = texture2D(leftEye, texCoord);
  vec4 r = texture2D(rightEye, texCoord);
  int x = int(gl_FragCoord.x) - origin.x;
  int rowFromTop = size.y - 1 - (int(gl_FragCoord.y) - origin.y);
  vec4 result;
  if (mode == 0)
  {
    // The lecture's red-green glasses: grey levels only (Rec. 601 luma).
    result = vec4(dot(l.rgb, vec3(0.299, 0.587, 0.114)), dot(r.rgb, vec3(0.299, 0.587, 0.114)),
      0.0, 1.0);
  }
  else if (mode == 4)
  {
    // Colour anaglyph: the right eye is already in the target; the colour mask lets only
    // the left eye's red through.
    result = l;
  }
  else
  {
    // The right eye is already in the target: keep it where the pattern says right.
    bool isLeft = (mode == 1) ? (rowFromTop % 2 == 0)
      : (mode == 2) ? (x % 2 == 0) : ((x + rowFromTop) % 2 == 0);
    if (!isLeft)
    {
      discard;
    }
    result = l;
  }
  gl_FragData[0] = vec4(result.rgb, 1.0);
)";

/**
 * Plugins/#9: the scene's steps (vtkRenderStepsPass) drawn from the current eye. It puts the
 * eye's camera (position, off-axis projection, navigation) on whatever camera is active when
 * it runs, so an eye pass that renders through a copy of the camera still draws the eye's
 * view, and widens the projection when the framebuffer it draws into is larger than the eye's
 * viewport (vtkGaussianBlurPass and vtkSobelGradientMagnitudePass add a border), so the
 * eye's view is the centre of it, as VTK does with the view angle for its own cameras.
 */
class vtkPxEyeScenePass : public vtkRenderPass
{
public:
  static vtkPxEyeScenePass* New()
  {
    auto* pass = new vtkPxEyeScenePass;
    pass->InitializeObjectBase();
    return pass;
  }
  vtkTypeMacro(vtkPxEyeScenePass, vtkRenderPass);

  /** The eye the stereo pass is drawing and the size of its viewport. */
  void setEye(vtkCamera* eyeCamera, int width, int height)
  {
    eyeCamera->GetPosition(this->Position);
    eyeCamera->GetFocalPoint(this->Focal);
    eyeCamera->GetViewUp(this->Up);
    this->Projection->DeepCopy(eyeCamera->GetExplicitProjectionTransformMatrix());
    if (eyeCamera->GetModelTransformMatrix())
    {
      this->Model->DeepCopy(eyeCamera->GetModelTransformMatrix());
    }
    this->Width = width;
    this->Height = height;
  }

  void Render(const vtkRenderState* s) override
  {
    this->NumberOfRenderedProps = 0;
    vtkRenderer* r = s->GetRenderer();
    vtkCamera* camera = r->GetActiveCamera();
    // The size vtkCameraPass will draw at: the framebuffer's, else the renderer's viewport.
    int w = 0, h = 0;
    if (auto* fbo = vtkOpenGLFramebufferObject::SafeDownCast(s->GetFrameBuffer()))
    {
      fbo->GetLastSize(w, h);
    }
    else
    {
      int x = 0, y = 0;
      r->GetTiledSizeAndOrigin(&w, &h, &x, &y);
    }
    if (camera && this->Width > 0 && this->Height > 0)
    {
      camera->SetModelTransformMatrix(this->Model);
      camera->SetFocalPoint(this->Focal);
      camera->SetViewUp(this->Up);
      // A camera copy (vtkCamera::DeepCopy in 9.1) keeps a stale model-view matrix, and
      // SetPosition with the same position does nothing: moving it away and back recomputes
      // the view and model-view transforms.
      camera->SetPosition(this->Position[0] + 1.0, this->Position[1], this->Position[2]);
      camera->SetPosition(this->Position);
      vtkNew<vtkMatrix4x4> projection;
      projection->DeepCopy(this->Projection);
      if (w > 0 && h > 0 && (w != this->Width || h != this->Height))
      {
        const double sx = static_cast<double>(this->Width) / w;
        const double sy = static_cast<double>(this->Height) / h;
        for (int j = 0; j < 4; ++j)
        {
          projection->SetElement(0, j, sx * projection->GetElement(0, j));
          projection->SetElement(1, j, sy * projection->GetElement(1, j));
        }
      }
      camera->SetExplicitProjectionTransformMatrix(projection);
      camera->UseExplicitProjectionTransformMatrixOn();
    }
    this->Steps->Render(s);
    this->NumberOfRenderedProps = this->Steps->GetNumberOfRenderedProps();
  }

  void ReleaseGraphicsResources(vtkWindow* w) override { this->Steps->ReleaseGraphicsResources(w); }

private:
  vtkPxEyeScenePass() = default;
  ~vtkPxEyeScenePass() override = default;
  vtkPxEyeScenePass(const vtkPxEyeScenePass&) = delete;
  void operator=(const vtkPxEyeScenePass&) = delete;

  vtkNew<vtkRenderStepsPass> Steps;
  vtkNew<vtkMatrix4x4> Projection;
  vtkNew<vtkMatrix4x4> Model;
  double Position[3] = { 0, 0, 0 };
  double Focal[3] = { 0, 0, -1 };
  double Up[3] = { 0, 1, 0 };
  int Width = 0;
  int Height = 0;
};
} // namespace

struct vtkPxStereoPass::Internals
{
  parallax::Screen Screen;
  parallax::HeadPose Head;
  double Ipd = 0.064;
  double Near = 0.05;
  double Far = 100.0;
  StereoMode Mode = StereoMode::Mono;
  StereoMode Effective = StereoMode::Mono;
  bool Valid = true;
  bool WarnedQuadBuffer = false;
  vtkSmartPointer<vtkMatrix4x4> Navigation;
  /** Plugins/#9: the scene's steps from the eye, and the pass drawn around them (or null). */
  vtkSmartPointer<vtkPxEyeScenePass> ScenePass = vtkSmartPointer<vtkPxEyeScenePass>::New();
  vtkSmartPointer<vtkRenderPass> EyePass;
  /** An eye's offscreen target: framebuffer, colour texture and depth, made once per size. */
  struct Target
  {
    vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer;
    vtkSmartPointer<vtkTextureObject> Texture;
    int Width = 0;
    int Height = 0;
  };
  Target Targets[2];

  /** Render one eye into Targets[index]; false if the eye is behind the screen. */
  bool renderIntoTexture(int index,
    vtkOpenGLRenderWindow* window,
    int w,
    int h,
    vtkCamera* camera,
    Eye eye,
    const vtkRenderState* s,
    vtkRenderPass* delegate)
  {
    Target& t = this->Targets[index];
    vtkOpenGLState* ostate = window->GetState();
    if (!t.Framebuffer || t.Width != w || t.Height != h)
    {
      if (t.Framebuffer)
      {
        t.Framebuffer->ReleaseGraphicsResources(window);
      }
      t.Texture = vtkSmartPointer<vtkTextureObject>::New();
      t.Texture->SetContext(window);
      t.Texture->SetMinificationFilter(vtkTextureObject::Nearest);
      t.Texture->SetMagnificationFilter(vtkTextureObject::Nearest);
      t.Texture->Allocate2D(w, h, 4, VTK_UNSIGNED_CHAR);
      t.Framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
      t.Framebuffer->SetContext(window);
      ostate->PushFramebufferBindings();
      t.Framebuffer->Bind();
      t.Framebuffer->AddColorAttachment(0, t.Texture);
      t.Framebuffer->AddDepthAttachment();
      ostate->PopFramebufferBindings();
      t.Width = w;
      t.Height = h;
    }
    if (!this->applyEye(camera, eye))
    {
      return false;
    }
    this->ScenePass->setEye(camera, w, h);
    // As vtkImageProcessingPass::RenderDelegate does, but with our camera: its camera copy
    // drops the explicit projection matrix in 9.1.
    ostate->PushFramebufferBindings();
    vtkRenderState eyeState(s->GetRenderer());
    eyeState.SetPropArrayAndCount(s->GetPropArray(), s->GetPropArrayCount());
    eyeState.SetFrameBuffer(t.Framebuffer);
    t.Framebuffer->Bind();
    t.Framebuffer->ActivateBuffer(0);
    t.Framebuffer->StartNonOrtho(w, h);
    ostate->vtkglViewport(0, 0, w, h);
    ostate->vtkglScissor(0, 0, w, h);
    ostate->vtkglEnable(GL_DEPTH_TEST);
    delegate->Render(&eyeState);
    ostate->PopFramebufferBindings();
    return true;
  }
  std::unique_ptr<vtkOpenGLQuadHelper> Quad;

  /** Put the camera at the eye with its off-axis frustum; false if the eye is behind. */
  bool applyEye(vtkCamera* camera, Eye eye)
  {
    const parallax::Vec3 e = this->Head.eye(eye, this->Ipd);
    parallax::EyeProjection p;
    try
    {
      p = parallax::OffAxisProjection::kooima(this->Screen, e, this->Near, this->Far);
    }
    catch (const parallax::Error&)
    {
      return false;
    }
    const parallax::Vec3 n = this->Screen.normal(), up = this->Screen.up();
    camera->SetPosition(e.data());
    camera->SetFocalPoint(e[0] - n[0], e[1] - n[1], e[2] - n[2]);
    camera->SetViewUp(up.data());
    vtkNew<vtkMatrix4x4> projection;
    p.Projection.toVtk(projection);
    camera->SetExplicitProjectionTransformMatrix(projection);
    camera->UseExplicitProjectionTransformMatrixOn();
    vtkNew<vtkMatrix4x4> model;
    if (this->Navigation)
    {
      model->DeepCopy(this->Navigation);
    }
    camera->SetModelTransformMatrix(model);
    return true;
  }
};

vtkStandardNewMacro(vtkPxStereoPass);

vtkPxStereoPass::vtkPxStereoPass()
  : P(std::make_unique<Internals>())
{
  this->SetDelegatePass(this->P->ScenePass);
}

vtkPxStereoPass::~vtkPxStereoPass() = default;

void vtkPxStereoPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "StereoMode: " << parallax::stereoModeName(this->P->Mode) << "\n";
  os << indent << "Ipd: " << this->P->Ipd << "\n";
  os << indent << "Screen: " << this->P->Screen.Name << "\n";
}

void vtkPxStereoPass::SetScreen(const parallax::Screen& screen)
{
  this->P->Screen = screen;
  this->Modified();
}

void vtkPxStereoPass::SetHeadPose(const parallax::HeadPose& head)
{
  this->P->Head = head;
  this->Modified();
}

void vtkPxStereoPass::SetIpd(double ipd)
{
  this->P->Ipd = ipd;
  this->Modified();
}

double vtkPxStereoPass::GetIpd() const
{
  return this->P->Ipd;
}

void vtkPxStereoPass::SetClippingDistances(double nearDistance, double farDistance)
{
  this->P->Near = nearDistance;
  this->P->Far = farDistance;
  this->Modified();
}

void vtkPxStereoPass::SetStereoMode(StereoMode mode)
{
  this->P->Mode = mode;
  this->Modified();
}

StereoMode vtkPxStereoPass::GetStereoMode() const
{
  return this->P->Mode;
}

StereoMode vtkPxStereoPass::GetEffectiveMode() const
{
  return this->P->Effective;
}

void vtkPxStereoPass::SetNavigation(vtkMatrix4x4* worldToRoom)
{
  this->P->Navigation = worldToRoom;
  this->Modified();
}

bool vtkPxStereoPass::GetLastRenderValid() const
{
  return this->P->Valid;
}

void vtkPxStereoPass::SetEyePass(vtkRenderPass* pass)
{
  if (pass == this->P->EyePass)
  {
    return;
  }
  this->P->EyePass = pass;
  this->SetDelegatePass(pass ? pass : this->P->ScenePass.Get());
}

vtkRenderPass* vtkPxStereoPass::GetEyePass() const
{
  return this->P->EyePass;
}

vtkRenderPass* vtkPxStereoPass::GetEyeScenePass() const
{
  return this->P->ScenePass;
}

bool vtkPxStereoPass::GetPickRay(double u, double v, double origin[3], double direction[3]) const
{
  const Internals& p = *this->P;
  Eye eye = Eye::Centre;
  switch (p.Mode)
  {
    case StereoMode::Left:
      eye = Eye::Left;
      break;
    case StereoMode::Right:
      eye = Eye::Right;
      break;
    case StereoMode::SideBySide:
    case StereoMode::SideBySideSqueezed:
      eye = u < 0.5 ? Eye::Left : Eye::Right;
      u = u < 0.5 ? 2.0 * u : 2.0 * u - 1.0;
      break;
    case StereoMode::TopBottom:
      eye = v >= 0.5 ? Eye::Left : Eye::Right;
      v = v >= 0.5 ? 2.0 * v - 1.0 : 2.0 * v;
      break;
    default:
      break;
  }
  const parallax::Vec3 e = p.Head.eye(eye, p.Ipd);
  if (p.Screen.distance(e) <= 1e-9)
  {
    return false;
  }
  // The point on the physical screen, then both ends of the sight line back into the world.
  const parallax::Vec3 r = p.Screen.right(), up = p.Screen.up();
  const double w = p.Screen.width(), h = p.Screen.height();
  parallax::Vec3 onScreen;
  for (int k = 0; k < 3; ++k)
  {
    onScreen[k] = p.Screen.LowerLeft[k] + u * w * r[k] + v * h * up[k];
  }
  const parallax::Transform roomToWorld =
    p.Navigation ? parallax::Transform::fromVtk(p.Navigation).inverse() : parallax::Transform();
  const parallax::Vec3 a = roomToWorld.applyPoint(e), b = roomToWorld.applyPoint(onScreen);
  double length = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    origin[k] = a[k];
    direction[k] = b[k] - a[k];
    length += direction[k] * direction[k];
  }
  length = std::sqrt(length);
  if (!(length > 0.0))
  {
    return false;
  }
  for (int k = 0; k < 3; ++k)
  {
    direction[k] /= length;
  }
  return true;
}

void vtkPxStereoPass::Render(const vtkRenderState* s)
{
  this->NumberOfRenderedProps = 0;
  vtkRenderer* r = s->GetRenderer();
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(r->GetRenderWindow());
  if (!this->DelegatePass || !window)
  {
    vtkErrorMacro("vtkPxStereoPass needs a delegate and an OpenGL render window");
    return;
  }
  vtkOpenGLState* ostate = window->GetState();
  vtkCamera* camera = r->GetActiveCamera();
  const CameraState saved(camera);
  Internals& p = *this->P;
  p.Valid = true;

  StereoMode mode = p.Mode;
  if (mode == StereoMode::QuadBuffer &&
      !(window->GetStereoCapableWindow() && window->GetStereoRender() &&
        window->GetStereoType() == VTK_STEREO_CRYSTAL_EYES))
  {
    if (!p.WarnedQuadBuffer)
    {
      vtkWarningMacro("Quad-buffer stereo needs a stereo-capable OpenGL visual (CrystalEyes); "
                      "this window has none, falling back to red-cyan anaglyph");
      p.WarnedQuadBuffer = true;
    }
    mode = StereoMode::AnaglyphRedCyan;
  }
  p.Effective = mode;

  double viewport[4];
  r->GetViewport(viewport);
  auto renderEye = [&](Eye eye, double x0, double y0, double x1, double y1)
  {
    const double w = viewport[2] - viewport[0], h = viewport[3] - viewport[1];
    if (!p.applyEye(camera, eye))
    {
      // The eye is on or behind this screen: show black, never a stale frame.
      p.Valid = false;
      r->SetViewport(
        viewport[0] + x0 * w, viewport[1] + y0 * h, viewport[0] + x1 * w, viewport[1] + y1 * h);
      int pw, ph, px, py;
      r->GetTiledSizeAndOrigin(&pw, &ph, &px, &py);
      r->SetViewport(viewport);
      vtkOpenGLState::ScopedglEnableDisable scissorSaver(ostate, GL_SCISSOR_TEST);
      ostate->vtkglEnable(GL_SCISSOR_TEST);
      ostate->vtkglViewport(px, py, pw, ph);
      ostate->vtkglScissor(px, py, pw, ph);
      ostate->vtkglClearColor(0.0, 0.0, 0.0, 1.0);
      ostate->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      return;
    }
    r->SetViewport(
      viewport[0] + x0 * w, viewport[1] + y0 * h, viewport[0] + x1 * w, viewport[1] + y1 * h);
    int eyeW = 0, eyeH = 0, eyeX = 0, eyeY = 0;
    r->GetTiledSizeAndOrigin(&eyeW, &eyeH, &eyeX, &eyeY);
    p.ScenePass->setEye(camera, eyeW, eyeH);
    this->DelegatePass->Render(s);
    this->NumberOfRenderedProps += this->DelegatePass->GetNumberOfRenderedProps();
    r->SetViewport(viewport);
  };

  switch (mode)
  {
    case StereoMode::Mono:
      renderEye(Eye::Centre, 0, 0, 1, 1);
      break;
    case StereoMode::Left:
      renderEye(Eye::Left, 0, 0, 1, 1);
      break;
    case StereoMode::Right:
      renderEye(Eye::Right, 0, 0, 1, 1);
      break;
    case StereoMode::QuadBuffer:
      // The window's CrystalEyes stereo renders twice and says which eye this is; VTK's own
      // eye shift is disabled so only our head-tracked eye positions count.
      camera->SetEyeAngle(0.0);
      renderEye(camera->GetLeftEye() ? Eye::Left : Eye::Right, 0, 0, 1, 1);
      break;
    case StereoMode::SideBySide:
    case StereoMode::SideBySideSqueezed:
      renderEye(Eye::Left, 0, 0, 0.5, 1);
      renderEye(Eye::Right, 0.5, 0, 1, 1);
      break;
    case StereoMode::TopBottom:
      renderEye(Eye::Left, 0, 0.5, 1, 1);
      renderEye(Eye::Right, 0, 0, 1, 0.5);
      break;
    default:
    {
      // The left eye (and for red-green also the right) into textures; the right eye straight
      // into the target; then one full-screen pass: a red-only copy for the colour anaglyph,
      // a pattern that discards the right eye's pixels for interlacing and checkerboard.
      int w, h, x, y;
      r->GetTiledSizeAndOrigin(&w, &h, &x, &y);
      const bool bothInTextures = mode == StereoMode::AnaglyphRedGreen;
      for (int i = 0; i < (bothInTextures ? 2 : 1); ++i)
      {
        if (!p.renderIntoTexture(
              i, window, w, h, camera, i == 0 ? Eye::Left : Eye::Right, s, this->DelegatePass))
        {
          renderEye(i == 0 ? Eye::Left : Eye::Right, 0, 0, 1, 1); // clears to black
          return;
        }
        this->NumberOfRenderedProps += this->DelegatePass->GetNumberOfRenderedProps();
      }
      if (!bothInTextures)
      {
        renderEye(Eye::Right, 0, 0, 1, 1);
        if (!p.Valid)
        {
          return;
        }
      }
      if (!p.Quad)
      {
        std::string fs = vtkOpenGLRenderUtilities::GetFullScreenQuadFragmentShaderTemplate();
        vtkShaderProgram::Substitute(fs,
          "//VTK::FSQ::Decl",
          "uniform sampler2D leftEye;\nuniform sampler2D rightEye;\nuniform int mode;\n"
          "uniform ivec2 origin;\nuniform ivec2 size;\n");
        vtkShaderProgram::Substitute(fs, "//VTK::FSQ::Impl", compositeShader);
        p.Quad = std::make_unique<vtkOpenGLQuadHelper>(window,
          vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(),
          fs.c_str(),
          "");
      }
      else
      {
        window->GetShaderCache()->ReadyShaderProgram(p.Quad->Program);
      }
      if (!p.Quad->Program || !p.Quad->Program->GetCompiled())
      {
        vtkErrorMacro("The stereo composite shader did not compile");
        return;
      }
      vtkTextureObject* left = p.Targets[0].Texture;
      vtkTextureObject* right = bothInTextures ? p.Targets[1].Texture.Get() : left;
      left->Activate();
      if (right != left)
      {
        right->Activate();
      }
      vtkShaderProgram* program = p.Quad->Program;
      program->SetUniformi("leftEye", left->GetTextureUnit());
      program->SetUniformi("rightEye", right->GetTextureUnit());
      program->SetUniformi("mode", compositeCode(mode));
      const int origin[2] = { x, y };
      const int size[2] = { w, h };
      program->SetUniform2i("origin", origin);
      program->SetUniform2i("size", size);
      vtkOpenGLState::ScopedglEnableDisable blendSaver(ostate, GL_BLEND);
      vtkOpenGLState::ScopedglEnableDisable depthSaver(ostate, GL_DEPTH_TEST);
      vtkOpenGLState::ScopedglColorMask maskSaver(ostate);
      ostate->vtkglDisable(GL_BLEND);
      ostate->vtkglDisable(GL_DEPTH_TEST);
      if (mode == StereoMode::AnaglyphRedCyan)
      {
        ostate->vtkglColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_FALSE);
      }
      ostate->vtkglViewport(x, y, w, h);
      ostate->vtkglScissor(x, y, w, h);
      p.Quad->Render();
      left->Deactivate();
      if (right != left)
      {
        right->Deactivate();
      }
      break;
    }
  }
}

void vtkPxStereoPass::ReleaseGraphicsResources(vtkWindow* w)
{
  this->Superclass::ReleaseGraphicsResources(w);
  this->P->Quad.reset();
  for (auto& t : this->P->Targets)
  {
    if (t.Framebuffer)
    {
      t.Framebuffer->ReleaseGraphicsResources(w);
    }
    if (t.Texture)
    {
      t.Texture->ReleaseGraphicsResources(w);
    }
    t = Internals::Target();
  }
}
