// The depth convention (framework/src/depth.rs): reversed-Z, near -> 1, far -> 0,
// cleared to 0. CLIP_ZERO_TO_ONE (set by the loader) says whether window depth is the
// NDC depth (glClipControl 0..1) or GL's (ndc + 1) / 2.

#ifndef CLIP_ZERO_TO_ONE
#define CLIP_ZERO_TO_ONE 1
#endif

// Whether nothing was drawn at this pixel (the depth buffer still holds its clear value).
bool depth_is_background(float window_depth)
{
    return window_depth <= 0.0;
}

// NDC depth of a window-space depth.
float depth_to_ndc(float window_depth)
{
#if CLIP_ZERO_TO_ONE
    return window_depth;
#else
    return window_depth * 2.0 - 1.0;
#endif
}

// The window-space depth of an NDC depth (what the depth test compares).
float ndc_to_depth(float ndc_z)
{
#if CLIP_ZERO_TO_ONE
    return ndc_z;
#else
    return ndc_z * 0.5 + 0.5;
#endif
}

// The NDC depth of the far plane, where the sky is.
#define NDC_FAR 0.0

// The NDC depth whose window depth is the clear value: a rectangle drawn there passes
// a test against the depth buffer only over the background (GL_GEQUAL) or only over
// what was drawn (GL_LESS).
#if CLIP_ZERO_TO_ONE
#define NDC_CLEAR_DEPTH 0.0
#else
#define NDC_CLEAR_DEPTH -1.0
#endif
