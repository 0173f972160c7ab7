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

// The bubble-local normal of the wobbled surface at the unit direction q, from two
// nearby wobbled points (a finite difference of E radians along two tangents).
vec3 wobbled_normal(vec3 q)
{
    vec3 helper = abs(q.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
    vec3 t1 = normalize(cross(helper, q));
    vec3 t2 = cross(q, t1);
    const float E = 0.01;
    vec3 p0 = wobbled(q);
    vec3 p1 = wobbled(normalize(q + E * t1));
    vec3 p2 = wobbled(normalize(q + E * t2));
    vec3 n = normalize(cross(p1 - p0, p2 - p0));
    return dot(n, q) < 0.0 ? -n : n;
}
