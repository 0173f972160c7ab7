// Where the view ray meets the bubble's true, wobbling surface, found per pixel
// (ExactSurface; not in the report).
//
// Why: the wobble (common/wobble.glsl) ripples: its slope reaches about 1 and a flat
// triangle of the 48×24 mesh misses the surface by up to 5 % of the radius, even the
// 96×48 mesh by 2 % (docs/reflections.md, *The exact surface*). The outline and the rim, where
// the bubble is brightest, are then a few pixels off. With ExactSurface what is drawn is
// not the surface but something that covers every pixel the surface can cover: in the
// main view a polygon around the silhouette of the sphere the wobble stays inside
// (bubble.vs, bubbles/src/render/silhouette.rs), in a cube face a shell, a sphere of
// radius ShellRadius just outside the wobble's reach. Each of its fragments walks its
// ray to the surface
//   g(t) = |o + t d| - (1 + wobble(normalize(o + t d))) = 0     (bubble-local, unit radius)
// and a ray that never gets inside is discarded. Only the ray through the fragment is
// used, never the point drawn, so the image does not depend on what was drawn.
//
// The surface lies between the spheres of radius 1 - a and 1 + a (a the wobble's
// amplitude). A ray that misses the outer one is discarded at once. Otherwise the ray
// marches a few steps from the outer sphere (g >= 0; not from the shell, so the result
// does not depend on the mesh) toward a point surely past the crossing it
// looks for: for a ray through the inner sphere (which lies inside the surface), where
// it enters that sphere (a front face) or leaves it (a back face); for a ray that passes
// between the spheres (the outer rim of the disc), its closest approach to the centre,
// and it misses when g stays positive. Marching finds the first crossing from the
// shell even where a ripple meets the ray twice near the outline; regula falsi (the
// Illinois variant: it keeps the bracket and still converges fast) then refines it.
#include "wobble.glsl"

uniform mat4 WorldInverse; // automatic

const int SURFACE_MARCH = 4;
const int SURFACE_REFINE = 4;

float surface_gap(vec3 o, vec3 d, float t)
{
    vec3 p = o + t * d;
    float r = length(p);
    return r - (1.0 + wobble(p / max(r, 1e-20)));
}

// Regula falsi (Illinois) on g between a (g = ga > 0) and b (g = gb <= 0).
float surface_refine(vec3 o, vec3 d, float a, float ga, float b, float gb)
{
    float t = b;
    int kept = 0; // which end the last two steps kept (Illinois halving)
    for (int i = 0; i < SURFACE_REFINE; ++i) {
        t = (a * gb - b * ga) / (gb - ga);
        float gt = surface_gap(o, d, t);
        if (gt > 0.0) {
            a = t;
            ga = gt;
            if (kept == 1) gb *= 0.5;
            kept = 1;
        } else {
            b = t;
            gb = gt;
            if (kept == -1) ga *= 0.5;
            kept = -1;
        }
    }
    return t;
}

// The first crossing of g marching from `outside` (g > 0) toward `inside`; false when g
// stays positive (the ray misses the surface).
//
// The march only brackets the crossing; the refinement runs once, after it. On llvmpipe
// a branch runs for every pixel whether or not any takes it, so a refinement inside the
// loop ran its four noise evaluations in every step the group of pixels marched: up to
// 21 evaluations a pixel where 9 are needed (docs/notebook.md, "twelfth pass").
bool surface_march(vec3 o, vec3 d, float outside, float inside, out float t)
{
    float a = outside;
    float ga = surface_gap(o, d, a);
    float b = a;
    float gb = ga;
    bool crossed = false;
    for (int i = 1; i <= SURFACE_MARCH; ++i) {
        b = mix(outside, inside, float(i) / float(SURFACE_MARCH));
        gb = surface_gap(o, d, b);
        if (gb <= 0.0) {
            crossed = true;
            break;
        }
        a = b;
        ga = gb;
    }
    // A ray that never crossed keeps its last point; the refinement's result is then not
    // used (refining a bracket without a crossing divides by a gap that may be zero).
    t = crossed ? surface_refine(o, d, a, ga, b, gb) : a;
    return crossed;
}

// The surface point in the direction of the ray's closest approach to the centre (at
// t = closest): what a missed ray reports (below).
vec3 surface_under(vec3 o, vec3 d, float closest)
{
    vec3 nearest = o + max(closest, 0.0) * d;
    float r = length(nearest);
    vec3 q = r > 1e-20 ? nearest / r : d;
    return q * (1.0 + wobble(q));
}

// The hit, bubble-local, for the shell fragment at world position `shell_world` seen
// from `eye_world`; false on a miss.
//
// On a miss `hit` is still a point of the surface: the one under the ray's closest
// approach to the centre, which for a ray just past the outline is next to where its
// neighbours hit. The caller discards a miss only after its texture lookups, because
// the GPU takes a lookup's mip level from the differences between the 2×2 pixels
// around it: a miss that carried the shell's own point (up to 10 % outside the
// surface on a coarse shell) gave its hit neighbours on the outline a reflection
// direction far off theirs, and so a needlessly blurred, wrongly coloured lookup.
bool surface_hit(vec3 eye_world, vec3 shell_world, bool front, out vec3 hit)
{
    vec3 o = (WorldInverse * vec4(eye_world, 1.0)).xyz;
    vec3 s = (WorldInverse * vec4(shell_world, 1.0)).xyz;
    vec3 to_shell = s - o;
    float t_shell = length(to_shell);
    vec3 d = to_shell / max(t_shell, 1e-20);
    float a = clamp(WobbleAmplitude, 0.0, MAX_WOBBLE);
    // The ray's closest approach to the centre: at t = closest, at distance sqrt(miss2).
    float closest = -dot(o, d);
    float miss2 = max(dot(o, o) - closest * closest, 0.0);
    // The spheres that bound the surface, each a thousandth of a radius further out of
    // its way: where the wobble's trough touches the inner sphere (sin = -1 in
    // wobble.glsl, on whole curves of the surface) g at the inner end of the march is 0
    // up to rounding, and a rounding to +0 made that ray miss, a pinhole through an
    // opaque-looking film that moved with the shell's tessellation.
    float inner_r = 1.0 - a - 1e-3;
    float outer_r = 1.0 + a + 1e-3;
    if (miss2 >= outer_r * outer_r) {
        hit = surface_under(o, d, closest);
        return false; // past the outer sphere: the wobble never reaches this far
    }
    // Through the inner sphere, which lies inside the surface, the crossing comes
    // before the ray enters it (front) or after it leaves it (back); between the spheres
    // (the outer rim of the disc) before the closest approach, if at all.
    float inner2 = inner_r * inner_r - miss2;
    float inside;
    if (inner2 > 0.0) {
        float half_chord = sqrt(inner2);
        inside = max(front ? closest - half_chord : closest + half_chord, 0.0);
    } else {
        inside = max(closest, 0.0);
    }
    // Where the ray enters (front) or leaves (back) the outer sphere: outside the
    // surface, and the same whatever the shell's tessellation.
    float half_outer = sqrt(outer_r * outer_r - miss2);
    float outside = max(front ? closest - half_outer : closest + half_outer, 0.0);
    if (front && inside <= outside) {
        hit = surface_under(o, d, closest);
        return false;
    }
    float t;
    if (!surface_march(o, d, outside, inside, t)) {
        hit = surface_under(o, d, closest);
        return false;
    }
    hit = o + t * d;
    return true;
}
