// The bubble's wobbling surface (report section 2.2), shared by the vertex stage (which
// moves the mesh) and the fragment stage (which, with PixelNormals, recomputes the
// normal of the true surface at each pixel instead of interpolating the mesh's).
//
// A point q of the unit sphere moves along itself by
//   WobbleAmplitude * sin(WOBBLE_WAVES * snoise(q * WobbleFrequency + NoiseOffset) + WobblePhase)
// of the radius. The noise input is the bubble-local point plus a bounded per-bubble
// offset, so it stays precise anywhere in the world; WobblePhase is reduced to
// [0, 2pi) on the CPU.
#include "simplex_noise.glsl"
#include "noise_offset.glsl"

uniform float WobbleAmplitude; // fraction of the radius, clamped to MAX_WOBBLE (set by the loader)
uniform float WobbleFrequency;
uniform float WobblePhase;

// The physical mode's shape instead (ModalShape): the soap bubble's lowest shape modes,
// six standing waves ShapeModes[k].w * P_l(q . ShapeModes[k].xyz) of degree l = 2 + k/2,
// their amplitudes now set each frame on the CPU (bubbles/src/physics/shape_modes.rs:
// the frequencies of a soap film's modes, equal energy in each). A constant in the
// bubble program's variants; a uniform in the program that wobbles the faces' meshes.
#ifdef VARIANT_MODAL_SHAPE
const bool ModalShape = VARIANT_MODAL_SHAPE;
#else
uniform bool ModalShape;
#endif
uniform vec4 ShapeModes[6];

const float WOBBLE_WAVES = 3.0;

// P_l(s) and its derivative, l = 2, 3, 4.
vec2 legendre(int l, float s)
{
    float s2 = s * s;
    if (l == 2) return vec2(1.5 * s2 - 0.5, 3.0 * s);
    if (l == 3) return vec2((2.5 * s2 - 1.5) * s, 7.5 * s2 - 1.5);
    return vec2((4.375 * s2 - 3.75) * s2 + 0.375, (17.5 * s2 - 7.5) * s);
}

// The modal shape's offset at q, and its gradient as a function of the point.
float modal_offset(vec3 q, out vec3 gradient)
{
    float f = 0.0;
    gradient = vec3(0.0);
    for (int k = 0; k < 6; k++) {
        vec2 p = legendre(2 + k / 2, dot(q, ShapeModes[k].xyz));
        f += ShapeModes[k].w * p.x;
        gradient += (ShapeModes[k].w * p.y) * ShapeModes[k].xyz;
    }
    return f;
}

float wobble(vec3 q)
{
    if (ModalShape) {
        vec3 unused;
        return modal_offset(q, unused);
    }
    float a = clamp(WobbleAmplitude, 0.0, MAX_WOBBLE);
    return a * sin(WOBBLE_WAVES * snoise(q * WobbleFrequency + NoiseOffset) + WobblePhase);
}

vec3 wobbled(vec3 q)
{
    return q * (1.0 + wobble(q));
}

// The wobbled point at the unit direction q, and (out) the bubble-local normal of the
// wobbled surface there. The surface is the zero set of G(p) = |p| - 1 - W(p / |p|), W
// the wobble as a function of the point (wobble(q) above, its noise's gradient exact:
// simplex_noise.glsl); at p = q (1 + W) the gradient of G is
// q - (∇W - q (q . ∇W)) / (1 + W). One noise evaluation for both, where a finite
// difference took three and was off by its step. The point is wobbled(q)'s bit for bit:
// snoise_gradient's value is snoise's, by the same operations. The vertex stages need
// both at each vertex; taking them from one evaluation halves their noise, which
// llvmpipe runs on the thread that issues the draws.
vec3 wobbled_with_normal(vec3 q, out vec3 normal)
{
    if (ModalShape) {
        vec3 g;
        float w = modal_offset(q, g);
        normal = normalize(q - (g - q * dot(q, g)) / (1.0 + w));
        return q * (1.0 + w);
    }
    float a = clamp(WobbleAmplitude, 0.0, MAX_WOBBLE);
    vec3 noise_gradient;
    float angle = WOBBLE_WAVES * snoise_gradient(q * WobbleFrequency + NoiseOffset, noise_gradient) + WobblePhase;
    float w = a * sin(angle);
    vec3 g = (a * cos(angle) * WOBBLE_WAVES * WobbleFrequency) * noise_gradient;
    normal = normalize(q - (g - q * dot(q, g)) / (1.0 + w));
    return q * (1.0 + w);
}

// The normal alone (the fragment stage of the exact surface, at its hit).
vec3 wobbled_normal(vec3 q)
{
    vec3 normal;
    wobbled_with_normal(q, normal);
    return normal;
}
