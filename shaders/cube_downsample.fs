// One mip level of one face of up to three cube maps of one size, in one pass: each
// texel the mean of the four below it (the box filter glGenerateMipmap applies), read as
// one bilinear sample of the level above at the corner they share. The level written is
// never read (a level range narrowed to the one above instead made Mesa move the
// texture to new storage, and the targets made before kept writing to the old). Used for a probe's lookup maps, where three blits a face and level cost
// more than the lamp correction they serve (README, "Lamp correction").

uniform samplerCube Source0;
uniform samplerCube Source1;
uniform samplerCube Source2;
uniform int Face;   // GL order: +x, -x, +y, -y, +z, -z
uniform float Size;        // this level's size in texels
uniform float SourceLevel; // the level above

layout(location = 0) out vec4 Out0;
layout(location = 1) out vec4 Out1;
layout(location = 2) out vec4 Out2;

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
    vec3 dir = face_direction(Face, gl_FragCoord.xy / Size * 2.0 - 1.0);
    Out0 = textureLod(Source0, dir, SourceLevel);
    Out1 = textureLod(Source1, dir, SourceLevel);
    Out2 = textureLod(Source2, dir, SourceLevel);
}
