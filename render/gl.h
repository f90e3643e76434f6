// The OpenGL headers as the renderer uses them: Mesa's libOSMesa exports every core entry
// point, so prototypes are enough (no loader). Include this, not GL/gl.h directly.
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/glext.h>
