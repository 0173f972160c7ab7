// One mip level of some faces of up to four cube maps of one size, in one layered draw:
// one instance a face (its layer, common/fullscreen.glsl), one output a map. Each
// texel is the mean of the four below it (the box filter glGenerateMipmap applies),
// read as one bilinear sample of the level above at the corner they share. The level
// written is never read (a level range narrowed to the one above instead made Mesa move
// the texture to new storage, and the targets made before kept writing to the old).
// Used for a probe's radiance and lookup maps, where a blit a map, face and level cost
// as much as the capture's draws (docs/notebook.md, "Lamp correction").
#include "common/views_fragment.glsl"

uniform samplerCube Source0;
uniform samplerCube Source1;
uniform samplerCube Source2;
uniform samplerCube Source3;
uniform int Maps;          // how many of them are bound (1 ..= 4)
uniform float Size;        // this level's size in texels
uniform float SourceLevel; // the level above
#ifdef LAYERED
#define FACE ViewLayer     // the layer of a layered cube map is its face
#else
uniform int Face;          // one face's level as the target
#define FACE Face
#endif

layout(location = 0) out vec4 Out0;
layout(location = 1) out vec4 Out1;
layout(location = 2) out vec4 Out2;
layout(location = 3) out vec4 Out3;

// The direction of face coordinates (sc, tc) in [-1, 1] (OpenGL's table, cube_map.rs).
vec3 face_direction(int face, vec2 st)
{
    float sc = st.x, tc = st.y;
    if (face == 0) return vec3(1.0, -tc, -sc);
    if (face == 1) return vec3(-1.0, -tc, sc);
    if (face == 2) return vec3(sc, 1.0, tc);
    if (face == 3) return vec3(sc, -1.0, -tc);
    if (face == 4) return vec3(sc, -tc, 1.0);
    return vec3(-sc, -tc, -1.0);
}

void main()
{
    // Row 0 of a face is t = 0, as the framebuffer's row 0.
    vec3 dir = face_direction(FACE, gl_FragCoord.xy / Size * 2.0 - 1.0);
    Out0 = textureLod(Source0, dir, SourceLevel);
    // Outputs past the bound maps have no draw buffer; their samplers are not read.
    Out1 = Maps > 1 ? textureLod(Source1, dir, SourceLevel) : vec4(0.0);
    Out2 = Maps > 2 ? textureLod(Source2, dir, SourceLevel) : vec4(0.0);
    Out3 = Maps > 3 ? textureLod(Source3, dir, SourceLevel) : vec4(0.0);
}
