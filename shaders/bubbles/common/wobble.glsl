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

const float WOBBLE_WAVES = 3.0;

float wobble(vec3 q)
{
    float a = clamp(WobbleAmplitude, 0.0, MAX_WOBBLE);
    return a * sin(WOBBLE_WAVES * snoise(q * WobbleFrequency + NoiseOffset) + WobblePhase);
}

vec3 wobbled(vec3 q)
{
    return q * (1.0 + wobble(q));
}

// The bubble-local normal of the wobbled surface at the unit direction q. The surface
// is the zero set of G(p) = |p| - 1 - W(p / |p|), W the wobble as a function of the
// point (wobble(q) above, its noise's gradient exact: simplex_noise.glsl); at
// p = q (1 + W) the gradient of G is q - (∇W - q (q . ∇W)) / (1 + W). One noise
// evaluation, where a finite difference took three and was off by its step.
vec3 wobbled_normal(vec3 q)
{
    float a = clamp(WobbleAmplitude, 0.0, MAX_WOBBLE);
    vec3 noise_gradient;
    float angle = WOBBLE_WAVES * snoise_gradient(q * WobbleFrequency + NoiseOffset, noise_gradient) + WobblePhase;
    float w = a * sin(angle);
    vec3 g = (a * cos(angle) * WOBBLE_WAVES * WobbleFrequency) * noise_gradient;
    return normalize(q - (g - q * dot(q, g)) / (1.0 + w));
}
