// How a bubble draw shades: uniforms (one program serves every way), or constants in
// the FACE_MESH variant (`ShaderProgram::specialised`), which draws a bubble into a
// cube face as its mesh wobbled once this frame (`face_bubbles_as_mesh`).
//
// Why constants: llvmpipe runs a branch on a uniform for every pixel even when none
// takes it (both sides are executed under a lane mask), so the exact surface's ray
// cast and the physical mode's glints cost every draw that does not use them. With
// them compiled out, a run of captures alone spent 1.24 instead of 2.43 ms a face
// drawing the other bubbles (docs/notebook.md, "Bubbles in a reflection").
#ifdef FACE_MESH
const bool ExactSurface = false;
const bool PreWobbled = true; // the mesh was wobbled this frame (transform feedback)
const int Mode = FACE_MESH_MODE;
#else
uniform bool ExactSurface; // the mesh is a shell; each pixel finds the true surface
const bool PreWobbled = false;
uniform int Mode;          // the render mode (bubble.fs's MODE_*)
#endif
