// The fragment-stage half of views.glsl.
#include "views.glsl"

#ifdef LAYERED
flat in int ViewIndex;
flat in int ViewLayer;
#define THIS_VIEW [ViewIndex]
#else
#define THIS_VIEW
#endif
