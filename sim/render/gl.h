// The one place the renderer includes GL: core-profile prototypes, resolved at link time against GLVND's
// libOpenGL, which exports every core GL ≤ 4.6 entry point and dispatches to the current EGL context.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
