#pragma once
// The one place that includes OpenGL. OSMesa exports every core 4.5 entry point, so the
// prototypes are used directly and no loader is needed. Link OSMesa only: with libGL
// linked first, every call goes to a dispatcher without a context and silently does
// nothing.

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>
#include <GL/osmesa.h>
