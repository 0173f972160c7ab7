// Per-view uniforms, for a shader drawn either one view at a time or LAYERED.
//
// One view per draw: `uniform mat4 X PER_VIEW;` declares a plain uniform and `X THIS_VIEW`
// reads it. LAYERED (the loader's layered variant, framework::ShaderProgram::layered):
// one instanced draw renders up to MAX_VIEWS views, instance i into layer Layers[i] of a
// layered target; every per-view uniform is then an array with one element per view,
// and `X THIS_VIEW` reads this view's element. Include views_vertex.glsl or
// views_fragment.glsl, which define THIS_VIEW for their stage.
#ifdef LAYERED
#define PER_VIEW [MAX_VIEWS]
#else
#define PER_VIEW
#endif
