#include "../../shaders/common/fullscreen.glsl"
