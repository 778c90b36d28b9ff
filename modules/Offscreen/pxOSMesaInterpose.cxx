// SPDX-License-Identifier: GPL-3.0-or-later
//
// Symbol interposers that let Debian's GLX-only VTK 9.1 initialise OpenGL on an OSMesa
// context (see README.md). They are exported from the executable, so they take precedence
// over libGLX and libGLEW for the whole process.
#include <GL/osmesa.h>

#include <dlfcn.h>

extern "C"
{
  // GLEW (a GLX build) resolves every entry point through glXGetProcAddressARB.
  __attribute__((visibility("default"))) void (*glXGetProcAddressARB(const unsigned char* name))()
  {
    return reinterpret_cast<void (*)()>(OSMesaGetProcAddress(reinterpret_cast<const char*>(name)));
  }

  __attribute__((visibility("default"))) void (*glXGetProcAddress(const unsigned char* name))()
  {
    return glXGetProcAddressARB(name);
  }

  // glewInit ends with glxewInit, which fails without a GLX display; by then the GL entry
  // points are loaded, so those two GLX-only failures count as success.
  __attribute__((visibility("default"))) unsigned int glewInit()
  {
    using GlewInit = unsigned int (*)();
    static GlewInit real = reinterpret_cast<GlewInit>(dlsym(RTLD_NEXT, "glewInit"));
    if (!real)
    {
      return 1; // GLEW_ERROR_NO_GL_VERSION
    }
    const unsigned int result = real();
    constexpr unsigned int glxVersion11Only = 3; // GLEW_ERROR_GLX_VERSION_11_ONLY
    constexpr unsigned int noGlxDisplay = 4;     // GLEW_ERROR_NO_GLX_DISPLAY
    return (result == glxVersion11Only || result == noGlxDisplay) ? 0 : result;
  }
}
