#include "common/fullscreen.glsl"
