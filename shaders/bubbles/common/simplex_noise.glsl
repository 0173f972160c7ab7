// 3D simplex noise, `float snoise(vec3 v)`, in [-1, 1], and its exact gradient,
// `snoise_gradient(v, out gradient)`.
//
// The algorithm of Ian McEwan and Stefan Gustavson ("webgl-noise", 2011), which the 2014
// report used, written here from its description: the simplex lattice is found by
// skewing space along (1,1,1); each of the four simplex corners hashes its integer
// lattice point with a permutation polynomial (34x + a)x mod 289 (no lookup tables);
// the hash picks one of 7x7 gradients spread over an octahedron; corner contributions
// fall off as (r² - |d|²)⁴ and their sum is scaled to about [-1, 1].
//
// Two variants, chosen by SNOISE_VARIANT (define it before including this file):
//   0  "webgl-noise" (default): the current upstream constants a = 10, r² = 0.5,
//      scale 105, which removed the 2011 version's small discontinuities;
//   1  "mcewan2011": the function the report used, a = 1, r² = 0.6, scale 42, and
//      the 2011 file's own forms of the corner offsets x2 and x3 (below).
// The CPU reference in bubbles/src/noise.rs follows this file operation by operation
// in f32; keep the two in step.
#ifndef SNOISE_VARIANT
#define SNOISE_VARIANT 0
#endif

#if SNOISE_VARIANT == 1
const float SNOISE_PERMUTE_ADD = 1.0;
const float SNOISE_RADIUS2 = 0.6;
const float SNOISE_SCALE = 42.0;
#else
const float SNOISE_PERMUTE_ADD = 10.0;
const float SNOISE_RADIUS2 = 0.5;
const float SNOISE_SCALE = 105.0;
#endif

vec3 snoise_mod289(vec3 x)
{
    return x - floor(x * (1.0 / 289.0)) * 289.0;
}

vec4 snoise_mod289(vec4 x)
{
    return x - floor(x * (1.0 / 289.0)) * 289.0;
}

// The permutation polynomial: a hash of integers 0..288 onto 0..288.
vec4 snoise_permute(vec4 x)
{
    return snoise_mod289((x * 34.0 + SNOISE_PERMUTE_ADD) * x);
}

// First-order Taylor expansion of 1/sqrt(r) around r = 0.7 (gradient lengths lie near it).
vec4 snoise_inv_sqrt(vec4 r)
{
    return 1.79284291400159 - 0.85373472095314 * r;
}

// The simplex around v: the offsets d[i] of v from its four corners and the corners'
// gradients g[i].
void snoise_corners(vec3 v, out vec3 d[4], out vec3 g[4])
{
    const float F3 = 1.0 / 3.0; // skew factor
    const float G3 = 1.0 / 6.0; // unskew factor

    // The simplex cell: skew, floor, then the offset of v from the cell origin.
    vec3 cell = floor(v + dot(v, vec3(F3)));
    vec3 d0 = v - cell + dot(cell, vec3(G3));

    // Which of the six tetrahedra: rank the components of d0.
    vec3 ge = step(d0.yzx, d0.xyz);
    vec3 lt = 1.0 - ge;
    vec3 o1 = min(ge.xyz, lt.zxy);
    vec3 o2 = max(ge.xyz, lt.zxy);

    // Offsets from the other three corners.
    vec3 d1 = d0 - o1 + G3;
#if SNOISE_VARIANT == 1
    // As the 2011 file forms them: x2 = x0 - i2 + 2.0 * C.xxx, x3 = x0 - 1. + 3.0 * C.xxx
    // (a subtraction of 1 then an addition of 0.5: one more rounding than d0 - 0.5).
    vec3 d2 = d0 - o2 + 2.0 * G3;
    vec3 d3 = d0 - 1.0 + 3.0 * G3;
#else
    // As upstream forms them now: x2 = x0 - i2 + C.yyy, x3 = x0 - D.yyy.
    vec3 d2 = d0 - o2 + F3; // 2 * G3
    vec3 d3 = d0 - 0.5; // d0 - 1 + 3 * G3
#endif

    // Hash the four corners' lattice points.
    cell = snoise_mod289(cell);
    vec4 h = snoise_permute(snoise_permute(snoise_permute(
                 cell.z + vec4(0.0, o1.z, o2.z, 1.0))
               + cell.y + vec4(0.0, o1.y, o2.y, 1.0))
               + cell.x + vec4(0.0, o1.x, o2.x, 1.0));

    // Map each hash to a gradient: a point of a 7x7 grid on [-1,1]², folded onto an
    // octahedron. The literal below is 1/7 as the original writes it; in float32 it
    // decides the grid cell at the edges, so it must not be "improved".
    const float ONE_SEVENTH = 0.142857142857;
    vec4 j = h - 49.0 * floor(h * ONE_SEVENTH * ONE_SEVENTH);
    vec4 gx_ = floor(j * ONE_SEVENTH);
    vec4 gy_ = floor(j - 7.0 * gx_);
    vec4 gx = gx_ * (2.0 * ONE_SEVENTH) + (0.5 * ONE_SEVENTH - 1.0);
    vec4 gy = gy_ * (2.0 * ONE_SEVENTH) + (0.5 * ONE_SEVENTH - 1.0);
    vec4 gz = 1.0 - abs(gx) - abs(gy);
    // Fold the lower half of the octahedron up: move x, y away from the axes by one
    // cell's sign where z < 0.
    vec4 fold = -step(gz, vec4(0.0));
    vec4 sx = floor(gx) * 2.0 + 1.0;
    vec4 sy = floor(gy) * 2.0 + 1.0;
    gx = gx + sx * fold;
    gy = gy + sy * fold;

    g[0] = vec3(gx.x, gy.x, gz.x);
    g[1] = vec3(gx.y, gy.y, gz.y);
    g[2] = vec3(gx.z, gy.z, gz.z);
    g[3] = vec3(gx.w, gy.w, gz.w);
    vec4 norm = snoise_inv_sqrt(vec4(dot(g[0], g[0]), dot(g[1], g[1]), dot(g[2], g[2]), dot(g[3], g[3])));
    g[0] *= norm.x;
    g[1] *= norm.y;
    g[2] *= norm.z;
    g[3] *= norm.w;
    d[0] = d0;
    d[1] = d1;
    d[2] = d2;
    d[3] = d3;
}

// Sum the corners' radially attenuated gradient ramps: t_i^4 (g_i . d_i), with
// t_i = max(r² - |d_i|², 0).
float snoise(vec3 v)
{
    vec3 d[4], g[4];
    snoise_corners(v, d, g);
    vec4 w = max(SNOISE_RADIUS2 - vec4(dot(d[0], d[0]), dot(d[1], d[1]), dot(d[2], d[2]), dot(d[3], d[3])), 0.0);
    w = w * w;
    return SNOISE_SCALE * dot(w * w, vec4(dot(g[0], d[0]), dot(g[1], d[1]), dot(g[2], d[2]), dot(g[3], d[3])));
}

// snoise(v), and its gradient: each d_i is v minus a corner fixed within the simplex,
// so the derivative of t_i^4 (g_i . d_i) is t_i^4 g_i - 8 t_i^3 (g_i . d_i) d_i. Exact,
// where a finite difference needs three evaluations and is off by its step.
float snoise_gradient(vec3 v, out vec3 gradient)
{
    vec3 d[4], g[4];
    snoise_corners(v, d, g);
    vec4 t = max(SNOISE_RADIUS2 - vec4(dot(d[0], d[0]), dot(d[1], d[1]), dot(d[2], d[2]), dot(d[3], d[3])), 0.0);
    vec4 t2 = t * t;
    vec4 t4 = t2 * t2;
    vec4 ramps = vec4(dot(g[0], d[0]), dot(g[1], d[1]), dot(g[2], d[2]), dot(g[3], d[3]));
    vec4 slopes = -8.0 * t2 * t * ramps;
    gradient = SNOISE_SCALE * (t4.x * g[0] + t4.y * g[1] + t4.z * g[2] + t4.w * g[3]
        + slopes.x * d[0] + slopes.y * d[1] + slopes.z * d[2] + slopes.w * d[3]);
    return SNOISE_SCALE * dot(t4, ramps);
}
