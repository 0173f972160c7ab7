// A bubble: a unit sphere (scaled by the node to its radius) whose vertices wobble along
// the normal by  WobbleAmplitude * sin(WOBBLE_WAVES * snoise(q * WobbleFrequency +
// NoiseOffset) + WobblePhase)  (report section 2.2). The noise input is the bubble-local
// unit-sphere point plus a bounded per-bubble offset, so it stays precise anywhere in
// the world; WobblePhase is reduced to [0, 2pi) on the CPU.
#include "common/simplex_noise.glsl"
#include "common/views_vertex.glsl"

layout(location = 0) in vec3 Vertex;

uniform mat4 World;                 // automatic
uniform mat4 WorldInverseTranspose; // automatic
uniform mat4 WorldViewProjection PER_VIEW; // automatic (per view when layered)
uniform float WobbleAmplitude;      // fraction of the radius, clamped to MAX_WOBBLE (set by the loader)
uniform float WobbleFrequency;
uniform float WobblePhase;
uniform vec3 NoiseOffset;

out vec3 WorldPosition;
out vec3 WorldNormal;
out vec3 LocalPosition;

const float WOBBLE_WAVES = 3.0;

float wobble(vec3 q)
{
    float a = clamp(WobbleAmplitude, 0.0, MAX_WOBBLE);
    return a * sin(WOBBLE_WAVES * snoise(q * WobbleFrequency + NoiseOffset) + WobblePhase);
}

vec3 displaced(vec3 q)
{
    return q * (1.0 + wobble(q));
}

void main()
{
    vec3 q = normalize(Vertex);
    // The normal of the displaced surface, from two nearby displaced points.
    vec3 helper = abs(q.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
    vec3 t1 = normalize(cross(helper, q));
    vec3 t2 = cross(q, t1);
    const float E = 0.01;
    vec3 p0 = displaced(q);
    vec3 p1 = displaced(normalize(q + E * t1));
    vec3 p2 = displaced(normalize(q + E * t2));
    vec3 n = normalize(cross(p1 - p0, p2 - p0));
    n = dot(n, q) < 0.0 ? -n : n;

    LocalPosition = q;
    WorldPosition = (World * vec4(p0, 1.0)).xyz;
    WorldNormal = mat3(WorldInverseTranspose) * n;
    gl_Position = WorldViewProjection THIS_VIEW * vec4(p0, 1.0);
    select_view_layer();
}
