// Correcting a stale reflection map for its lamps' change since the capture (not in
// the report; the counterpart for light of common/parallax.glsl's for position).
//
// A lamp that moves changes the light on everything a probe's faces see, so every face
// is out of date as soon as any lamp moves, and re-lighting a face costs most of a
// capture. Each capture also keeps the surface its lamps lit, in three lookup maps
// (framework `CubeCapture::with_lookup_maps`, shaders/framework/deferred_composite.fs):
// albedo and specular; normal and coverage; the radiance without the lamps, and the
// distance from the capture's centre times coverage. The sampler lights that surface
// twice, with the lamps as they are now and as they were when the face was captured
// (the CPU keeps the last frames' lamps), and adds the difference to the map:
//
//   env = max(map + T * (lamps_now(surface) - lamps_then(surface)), T * unlit)
//
// where T is what still shows through the bubbles drawn over the face (the map's
// alpha, framework Blend::Alpha / Transmit). A face captured this frame gets exactly
// the map (the two terms are the same numbers). The floor: whatever the lamps do, the
// face shows at least what it shows without them; the lamps lit at an averaged surface
// can overshoot what the map averaged (a lamp close to a wall, its spot's peak), and
// the correction would then take the map below black. Why a correction and not lamps lit
// at lookup alone (a map without lamps, lit where sampled): the lookup maps are mip
// filtered like the map, so the lamps then light an averaged surface where the map
// averages the lit one, and at the rim and the ripples, where the coarse levels are
// read, that cost three times the error of a fresh baked map (docs/notebook.md, "Lamp
// correction"). The correction carries that filtering error only for the
// change, which is small while the face is young.
#include "../../framework/common/blinn_phong.glsl"

uniform samplerCube LookupAlbedo;   // rgb albedo, a specular strength
uniform samplerCube LookupNormal;   // xyz normal, a coverage
uniform samplerCube LookupUnlit;    // rgb the radiance without lamps, a distance × coverage
// Per face (GL order): where it was captured (world, relative to the eye), and whether
// it is corrected (1: captured in an earlier frame the lamp history still holds; 0:
// this frame, or too long ago to know).
uniform vec3 ProbeEye[6];
uniform float FaceCorrected[6];
// The lamps (bubbles/src/reflections/lamp_history.rs), two entries each: position
// (relative to the eye now) and range; colour × intensity. LampNow[2i], [2i + 1]: lamp i
// this frame; LampThen[2(f·LampCount + i)], [… + 1]: lamp i as it was when face f of
// this bubble's map was captured. Uniforms, not a table texture: with the lamps in a
// texture, its four fetches a lamp were a quarter of the correction's cost on llvmpipe.
uniform int LampCount;
uniform vec4 LampNow[2 * MAX_CORRECTED_LAMPS];
uniform vec4 LampThen[12 * MAX_CORRECTED_LAMPS];

// How the light of the lamps on the surface patch of radius `patch` at p toward `eye`
// changed since face `face` was captured. A lamp that did not change adds nothing (the
// same numbers in both).
vec3 lamps_change(int face, vec3 n, vec3 p, float patch, vec3 eye, vec4 albedo_spec)
{
    vec3 change = vec3(0.0);
    vec3 v = normalize(eye - p);
    int then = 2 * face * LampCount;
    for (int i = 0; i < LampCount; ++i) {
        vec4 at_now = LampNow[2 * i];
        vec4 at_then = LampThen[then + 2 * i];
        vec3 color_now = LampNow[2 * i + 1].rgb;
        vec3 color_then = LampThen[then + 2 * i + 1].rgb;
        if (at_now == at_then && color_now == color_then) {
            continue;
        }
        change += point_light_toward(n, p, v, albedo_spec.rgb, albedo_spec.a, at_now.xyz, color_now, at_now.w, patch)
            - point_light_toward(n, p, v, albedo_spec.rgb, albedo_spec.a, at_then.xyz, color_then, at_then.w, patch);
    }
    return change;
}

// `radiance` (the map along `dir`, the lookup direction from the centre of the face
// `face`) corrected for the lamps' change since that face's capture; the lookup maps
// are sampled with the radiance's derivatives.
vec3 lamp_corrected(vec4 radiance, vec3 dir, int face)
{
    // All three sampled, and the footprint's angle taken, before any branch:
    // derivatives need the whole quad.
    vec3 u = normalize(dir);
    float angle = max(length(dFdx(u)), length(dFdy(u)));
    vec4 normal_coverage = texture(LookupNormal, dir);
    vec4 albedo_spec = texture(LookupAlbedo, dir);
    vec4 unlit_distance = texture(LookupUnlit, dir);
    float coverage = normal_coverage.a;
    if (!(coverage > 1e-4) || FaceCorrected[face] == 0.0) {
        return radiance.rgb; // sky, a face too old to know, or one captured this frame
    }
    float distance = unlit_distance.a / coverage;
    float len = length(normal_coverage.xyz);
    vec3 n = len > 1e-6 ? normal_coverage.xyz / len : vec3(0.0);
    vec3 eye = ProbeEye[face];
    vec3 p = eye + u * distance;
    // The surface the filtered lookup averages: the pixel's footprint (its angle seen
    // from the centre), at least a texel of level 0 (2 / size across at a face's
    // middle); its half is the patch's radius.
    float texel = 2.0 / float(textureSize(LookupNormal, 0).x);
    float patch = 0.5 * distance * max(angle, texel);
    vec3 change = lamps_change(face, n, p, patch, eye, albedo_spec);
    float t = radiance.a;
    return max(radiance.rgb + t * change, t * unlit_distance.rgb);
}
