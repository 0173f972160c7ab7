// A cube map looked up through its faces as a 2D array (framework CubeMap::faces):
// the face a direction falls on and its coordinates there, as GL's cube map lookup takes
// them (the OpenGL spec's table of major axes), and the coordinates' change across the
// pixel for the mip level. llvmpipe samples a 2D array several times faster than a cube
// map; the seamless filtering across a face's edge is done here (cube_faces_texture).

// The face a direction falls on (GL order +x, -x, +y, -y, +z, -z): its largest component.
int cube_face(vec3 r)
{
    vec3 a = abs(r);
    if (a.x >= a.y && a.x >= a.z) return r.x >= 0.0 ? 0 : 1;
    if (a.y >= a.z) return r.y >= 0.0 ? 2 : 3;
    return r.z >= 0.0 ? 4 : 5;
}

// (sc, tc, ma) of v on `face`: the face's two axes and its major axis, linear in v.
vec3 cube_face_axes(vec3 v, int face)
{
    if (face == 0) return vec3(-v.z, -v.y, v.x);
    if (face == 1) return vec3(v.z, -v.y, -v.x);
    if (face == 2) return vec3(v.x, v.z, v.y);
    if (face == 3) return vec3(v.x, -v.z, -v.y);
    if (face == 4) return vec3(v.x, -v.y, v.z);
    return vec3(-v.x, -v.y, -v.z);
}

// The coordinates in [0, 1]² of r on `face`, and their change along dx and dy (the
// direction's change to the next pixel): the quotient rule on (sc/ma, tc/ma).
void cube_face_coordinates(vec3 r, vec3 dx, vec3 dy, int face,
                           out vec2 st, out vec2 dst_dx, out vec2 dst_dy)
{
    vec3 p = cube_face_axes(r, face);
    vec3 px = cube_face_axes(dx, face);
    vec3 py = cube_face_axes(dy, face);
    st = 0.5 * p.xy / p.z + 0.5;
    dst_dx = 0.5 * (px.xy * p.z - p.xy * px.z) / (p.z * p.z);
    dst_dy = 0.5 * (py.xy * p.z - p.xy * py.z) / (p.z * p.z);
}

// The world axis (0 x, 1 y, 2 z) that a face's s (.x) and t (.y) coordinates run along,
// from cube_face_axes.
ivec2 cube_face_minor_axes(int face)
{
    if (face < 2) return ivec2(2, 1);
    if (face < 4) return ivec2(0, 2);
    return ivec2(0, 1);
}

// The face across the edge of `face` that r is nearest along `axis`: the face of that
// axis, on r's side.
int cube_face_across(vec3 r, int axis)
{
    return 2 * axis + (r[axis] >= 0.0 ? 0 : 1);
}

// r on `face` at the mip level of the gradients (dst_dx, dst_dy) of another face.
vec4 cube_face_sample(sampler2DArray faces, vec3 r, int face, vec2 dst_dx, vec2 dst_dy)
{
    vec3 p = cube_face_axes(r, face);
    vec2 st = 0.5 * p.xy / p.z + 0.5;
    return textureGrad(faces, vec3(st, float(face)), dst_dx, dst_dy);
}

// r looked up on the faces with the mip level of its change across the pixel, seamless
// as a cube map's filter is: within half a texel of a face's edge, the bilinear filter
// of one face clamps to the edge texel where the cube's reaches across to the texel
// beyond the edge. There, the texel beyond is blended in by its share of the footprint
// (1/2 at the edge, 0 half a texel in), sampled on the face across (r projected there
// falls just outside its [0, 1], so it clamps to that face's texel at the shared edge),
// at the level of the face r is on, as the cube's filter reads one level for both.
// Without it, every edge shows as a seam once a bubble's reflection reads a coarse mip
// (at 8x8 texels a face, half a texel is 1/16 of the face).
vec4 cube_faces_texture(sampler2DArray faces, vec3 r, vec3 dx, vec3 dy)
{
    int face = cube_face(r);
    vec2 st, dst_dx, dst_dy;
    cube_face_coordinates(r, dx, dy, face, st, dst_dx, dst_dy);
    vec4 here = textureGrad(faces, vec3(st, float(face)), dst_dx, dst_dy);

    // The texel size at the level the filter reads (its footprint's longer side).
    float size = float(textureSize(faces, 0).x);
    float footprint = max(length(dst_dx), length(dst_dy)) * size;
    float texel = max(footprint, 1.0) / size;
    // Each coordinate's distance to its nearer edge, in texels, and the weight of the
    // texel beyond that edge.
    vec2 to_edge = min(st, 1.0 - st) / texel;
    vec2 beyond = clamp(0.5 - to_edge, 0.0, 0.5);
    if (beyond.x == 0.0 && beyond.y == 0.0) return here;

    ivec2 axes = cube_face_minor_axes(face);
    vec4 sum = here * (1.0 - beyond.x - beyond.y);
    if (beyond.x > 0.0)
        sum += beyond.x * cube_face_sample(faces, r, cube_face_across(r, axes.x), dst_dx, dst_dy);
    if (beyond.y > 0.0)
        sum += beyond.y * cube_face_sample(faces, r, cube_face_across(r, axes.y), dst_dx, dst_dy);
    return sum;
}

// As texture(cube, r): the mip level from r's change across the pixel quad.
vec4 cube_faces_texture(sampler2DArray faces, vec3 r)
{
    return cube_faces_texture(faces, r, dFdx(r), dFdy(r));
}

// The same calls on a cube map, so a shader can take either.
vec4 cube_faces_texture(samplerCube cube, vec3 r)
{
    return texture(cube, r);
}
