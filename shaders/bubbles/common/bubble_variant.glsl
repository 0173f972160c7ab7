// How a bubble draw shades: its render mode, its surface and whether it corrects for
// parallax. Every draw's program is a variant with these as constants
// (`ShaderProgram::specialised`, `BubbleVariant` in bubbles/src/render/app/loading.rs);
// the program the variants come from, every choice a uniform, is never drawn with: it
// holds the uniform values they share.
//
// Why constants: llvmpipe runs a branch on a uniform for every pixel even when none
// takes it (both sides are executed under a lane mask), so the exact surface's ray
// cast, the physical mode's glints and the parallax correction cost every draw that
// does not use them (docs/reflections.md, "What a frame pays for").
//
// FACE_MESH: a bubble drawn into a cube face as its mesh wobbled once this frame
// (transform feedback, `face_bubbles_as_mesh`); Vertex and Normal are the wobbled ones.
// The render modes (bubble.fs).
#define MODE_RADIAL 0
#define MODE_NOISE 1
#define MODE_CUBEMAP 2
#define MODE_FINAL 3
#define MODE_UNDERWATER 4
#define MODE_PHYSICAL 5

#ifdef VARIANT_MODE
const int Mode = VARIANT_MODE;
const bool ExactSurface = VARIANT_EXACT_SURFACE;
const bool ParallaxCorrection = VARIANT_PARALLAX;
#ifdef FACE_MESH
const bool PreWobbled = true;
#else
const bool PreWobbled = false;
#endif
#else
uniform int Mode;          // the render mode (bubble.fs's MODE_*)
uniform bool ExactSurface; // the mesh is a shell; each pixel finds the true surface
uniform bool ParallaxCorrection;
const bool PreWobbled = false;
#endif
