// A bubble's surface (report section 2): translucency, the radial and noise colour
// components, and the reflection from its own dynamic cube map, outside and inside.
//
// Translucency (2.1):  alpha = c - f(N.V),  f(x) = (c - AlphaCentre) * x^AlphaPower,
//   c = AlphaRim: a clear middle (alpha = AlphaCentre where the surface faces the eye)
//   and a more opaque, coloured rim (alpha -> c at grazing angles).
// Radial colour (2.2): the same f, normalised to [0, 1] ("facing"), picks a film
//   thickness between RadialThickness.x (rim) and RadialThickness.y (facing), looked up
//   in the thin-film gradient.
// Noise colour (2.2): snoise of the bubble-local point picks a thickness between
//   NoiseThickness.x (noise -1) and NoiseThickness.y (noise +1).
// Reflection (2.3): the bubble's cube map along reflect(-V, N); on the inner surface N
//   is flipped to face the eye, so the inside reflects too.
// Final (fig. 6): film = mix(radial, noise, NoiseWeight);
//   rgb = ReflectionWeight * env * mix(1, film, FilmTint) + FilmWeight * film.
// Surface: the report's is the mesh's, its normal computed per vertex and interpolated;
//   with ExactSurface the mesh is a shell and each pixel finds where its ray meets the
//   true surface (common/surface_hit.glsl), which then gives the position, the normal
//   (the wobbled surface's own, common/wobble.glsl), the colour noise and the film
//   thickness, whatever the mesh's tessellation.
//
// Parallax: a map captured at another centre (stale, or lent) is looked up through
//   common/parallax.glsl.
// Lamp correction (LAMP_CORRECTION, not in the report): a face captured some frames
//   ago is corrected for how its lamps changed since (common/lamp_correction.glsl).
//
// Physical (mode 6, not in the report): the film reflects R(d, cos θ) of what it sees
// and transmits 1 - R of what is behind it, per channel (the reflectance table,
// common/film_table.glsl), at the thickness d of a draining film
// (common/film_thickness.glsl). The two outputs go to dual-source blending:
//   dst = Color + Transmittance * dst.
// Glints: the sun and the nearest lamps reflected by the same R through a sharp,
// normalised Blinn-Phong lobe (a nearly perfect mirror), in the main view. Everything
// is HDR; the tone map comes after.
#include "common/wobble.glsl"
#include "common/surface_hit.glsl"
#include "common/bubble_variant.glsl"
#include "common/parallax.glsl"
#include "common/film_table.glsl"
#include "common/film_thickness.glsl"
#include "../framework/common/point_light.glsl"
#include "common/thin_film.glsl"
#include "../framework/common/views_fragment.glsl"
#include "../framework/common/depth.glsl"
// Included whatever the defines: an #include inside an inactive #if would take the
// #line that follows it along, and the compiler's line numbers after it would be wrong.
#include "common/lamp_correction.glsl"
// Not for a bubble drawn into a cube face (FACE_MESH): a few texels seen through a film
// that reflects a few per cent, where the correction's lookups and lamps cost every
// capture (docs/notebook.md, "Lamp correction"). Nor for a bubble whose map no lamp
// changed since its faces were captured (VARIANT_LAMPS_UNCHANGED): the correction would
// add nothing, at the price of its lookups and its lamp loop at every pixel.
#if defined(LAMP_CORRECTION) && !defined(FACE_MESH) && !defined(VARIANT_LAMPS_UNCHANGED)
#define CORRECTS_LAMPS
uniform bool CorrectLamps; // this bubble's map has lookup maps (not the sky's alone)
#endif

uniform samplerCube Reflection;
uniform vec3 ViewPosition PER_VIEW; // automatic
uniform float AlphaRim;
uniform float AlphaCentre;
uniform float AlphaPower;
uniform vec2 RadialThickness;
uniform vec2 NoiseThickness;
uniform float ColourNoiseFrequency;
uniform float NoiseWeight;
uniform float ReflectionWeight;
uniform float FilmWeight;
uniform float FilmTint;
uniform mat4 World;                 // automatic
uniform mat4 WorldInverseTranspose; // automatic
#ifndef FACE_MESH
// Drawn as the polygon around the silhouette (bubble.vs), which lies in front of the
// whole bubble: the depth test against the opaque scene passed it wherever the scene is
// farther than the bubble's nearest point, and the hit is tested here against that
// depth (SceneDepth: a copy of the G-buffer's made before the bubbles are drawn,
// bubbles/src/render/app/frame.rs), as the test would test the surface itself.
uniform int Silhouette;
uniform sampler2D SceneDepth;
uniform mat4 WorldViewProjection PER_VIEW; // automatic
#endif

in vec3 WorldPosition;
in vec3 WorldNormal;
in vec3 LocalPosition;
#ifdef FACE_MESH
in float FaceFilmNm; // bubble.vs
in vec3 FarWorldPosition;
in vec3 FarNormal;
in vec3 FarLocalPosition;
in float FarFilmNm;
#endif
uniform vec3 SunDirection;            // toward the sun, world
uniform vec3 SunIrradiance;           // the sun disc's radiance times its solid angle
uniform int GlintCount;
uniform vec3 GlintPosition[MAX_GLINTS];  // lamps, world
uniform vec3 GlintIntensity[MAX_GLINTS]; // colour * intensity
uniform float GlintRadius[MAX_GLINTS];

layout(location = 0, index = 0) out vec4 Color;
layout(location = 0, index = 1) out vec4 Transmittance;

const float GLINT_SHININESS = 3000.0;

// How much of the irradiance `e` from direction `l` the film's mirror lobe sends toward
// v, before the film's reflectance. The lobe is a few tenths of a degree wide
// (shininess 3000: at 1° from the mirror direction it is down to 1/e), so where it is
// not negligible the half vector is the normal to within that, and the film's
// reflectance there is the one already looked up at n.v: one table lookup a pixel,
// not one a light (each a texture fetch, the costliest step of the physical shading on
// llvmpipe; docs/notebook.md, "Glints").
vec3 glint_lobe(vec3 n, vec3 v, vec3 l, vec3 e)
{
    vec3 h = normalize(l + v);
    float ndl = max(dot(n, l), 0.0);
    float lobe = (GLINT_SHININESS + 8.0) / (8.0 * 3.14159265) * pow(max(dot(n, h), 0.0), GLINT_SHININESS);
    return e * (lobe * ndl);
}

// The physical film: reflected light (returned) and transmittance (out).
//
// For a bubble drawn into a cube face (FACE_MESH), the film's thickness is the mesh's,
// interpolated: its two noise evaluations a texel were most of what such a bubble cost.
// Not the glints there either: a texel spans
// several degrees of the bubble's normal, the lobe one, so a texel's centre meets a
// glint by chance (about one in twenty) and then holds all of it — an alias, not the
// highlight — while the sun's and up to eight lamps' lobes cost every texel of every
// bubble in every face (docs/reflections.md, "What a frame pays for").
vec3 physical(vec3 n, vec3 v, vec3 env, vec3 q, vec3 position, out vec3 transmit)
{
#ifdef FACE_MESH
    float d = FaceFilmNm;
#else
    float d = film_thickness(q);
#endif
    vec3 r = film_reflectance(d, max(dot(n, v), 0.0));
    transmit = 1.0 - r;
#ifdef FACE_MESH
    return r * env;
#else
    vec3 glints = glint_lobe(n, v, SunDirection, SunIrradiance);
    for (int i = 0; i < GlintCount && i < MAX_GLINTS; ++i) {
        vec3 to_light = GlintPosition[i] - position;
        float dist = length(to_light);
        vec3 e = GlintIntensity[i] * light_attenuation(dist, GlintRadius[i]);
        glints += glint_lobe(n, v, to_light / max(dist, 1e-6), e);
    }
    return r * (env + glints);
#endif
}

// The report's modes: a wall's colour and alpha, from n.v, the point its colour noise
// is taken at, and its reflection.
vec4 report_colour(float ndv, vec3 colour_point, vec3 env)
{
    float facing = pow(ndv, AlphaPower);
    float alpha = AlphaRim - (AlphaRim - AlphaCentre) * facing;

    vec3 radial = film_colour(mix(RadialThickness.x, RadialThickness.y, facing));
    float noise = snoise(colour_point * ColourNoiseFrequency + NoiseOffset.zxy);
    vec3 noisy = film_colour(mix(NoiseThickness.x, NoiseThickness.y, noise * 0.5 + 0.5));

    vec3 rgb;
    if (Mode == MODE_RADIAL) {
        rgb = radial;
    } else if (Mode == MODE_NOISE) {
        rgb = noisy;
    } else if (Mode == MODE_CUBEMAP) {
        rgb = env;
        alpha = 1.0;
    } else if (Mode == MODE_UNDERWATER) {
        rgb = env;
    } else {
        vec3 film = mix(radial, noisy, NoiseWeight);
        rgb = ReflectionWeight * env * mix(vec3(1.0), film, FilmTint) + FilmWeight * film;
    }
    return vec4(rgb, alpha);
}

#ifdef FACE_MESH
// A bubble in a cube face is drawn once, as its near wall (front faces), and shades
// its far wall too, at the point bubble.vs found behind each vertex: one rasterisation
// and one blend a bubble instead of two draws, which were most of what the other
// bubbles cost a capture (docs/notebook.md, "Both walls of a bubble in a face").
// Its point, normal (flipped to face the eye: the inside) and film thickness are
// interpolated like the near wall's. A face whose eye is inside the bubble
// draws its back faces instead, each its own wall alone (gl_FrontFacing false).
struct FarWall {
    float ndv;
    vec3 env;
};

FarWall far_wall()
{
    vec3 n = -normalize(mat3(WorldInverseTranspose) * FarNormal);
    vec3 to_eye = ViewPosition THIS_VIEW - FarWorldPosition;
    vec3 v = to_eye / max(length(to_eye), 1e-20);
    vec3 dir = parallax_corrected(reflect(-v, n), World[3].xyz);
    return FarWall(clamp(dot(n, v), 0.0, 1.0), texture(Reflection, dir).rgb);
}
#endif

void main()
{
    // The surface point: q its direction from the centre (bubble-local), position in
    // the world.
    vec3 q = normalize(LocalPosition);
    vec3 position = WorldPosition;
    // A ray that misses the exact surface is discarded after the reflection's lookup,
    // not before: its neighbours' mip level needs its direction (surface_hit.glsl).
    bool missed = false;
    if (ExactSurface) {
        vec3 hit;
        missed = !surface_hit(ViewPosition THIS_VIEW, WorldPosition, gl_FrontFacing, hit);
        q = normalize(hit);
        position = (World * vec4(hit, 1.0)).xyz;
#ifndef FACE_MESH
        // Behind the opaque scene (the depth test's GL_GREATER with reversed-Z, at the
        // hit): as missed.
        vec4 clip = WorldViewProjection THIS_VIEW * vec4(hit, 1.0);
        float scene = texelFetch(SceneDepth, ivec2(gl_FragCoord.xy), 0).r;
        missed = missed || (Silhouette != 0 && !(ndc_to_depth(clip.z / clip.w) > scene));
#endif
    }
    vec3 n = ExactSurface
        ? normalize(mat3(WorldInverseTranspose) * wobbled_normal(q))
        : normalize(WorldNormal);
    n = gl_FrontFacing ? n : -n;
    vec3 to_eye = ViewPosition THIS_VIEW - position;
    vec3 v = to_eye / max(length(to_eye), 1e-20);
    float ndv = clamp(dot(n, v), 0.0, 1.0);

    // Mipmapped: a small bubble samples a filtered map instead of aliasing.
    vec3 dir = parallax_corrected(reflect(-v, n), World[3].xyz);
    vec4 radiance = texture(Reflection, dir);
    vec3 env = radiance.rgb;
#ifdef CORRECTS_LAMPS
    if (CorrectLamps) {
        env = lamp_corrected(radiance, dir, cube_face(dir));
    }
#endif
    if (missed) {
        discard;
    }
    if (Mode == MODE_PHYSICAL) {
        vec3 transmit;
        Color = vec4(physical(n, v, env, q, position, transmit), 1.0);
#ifdef FACE_MESH
        if (gl_FrontFacing) {
            // The far wall, seen through this one: its light filtered by this wall's
            // transmittance, and what is behind filtered by both.
            FarWall far = far_wall();
            vec3 r = film_reflectance(FarFilmNm, far.ndv);
            Color.rgb += transmit * (r * far.env);
            transmit *= 1.0 - r;
        }
#endif
        // Its alpha: the mean, what a probe's map keeps of what shows through.
        Transmittance = vec4(transmit, dot(transmit, vec3(1.0 / 3.0)));
        return;
    }

    // The report's point is the mesh's (slightly inside the sphere between vertices).
    vec3 colour_point = ExactSurface ? q : LocalPosition;
    Color = report_colour(ndv, colour_point, env);
#ifdef FACE_MESH
    if (gl_FrontFacing) {
        // The far wall seen through this one: A = 1 - (1 - a)(1 - a_far) of what is
        // behind is covered, by the near wall's colour over the far wall's.
        FarWall far = far_wall();
        vec4 behind = report_colour(far.ndv, FarLocalPosition, far.env);
        float alpha = 1.0 - (1.0 - Color.a) * (1.0 - behind.a);
        vec3 premultiplied = Color.a * Color.rgb + (1.0 - Color.a) * behind.a * behind.rgb;
        Color = vec4(alpha > 0.0 ? premultiplied / alpha : Color.rgb, alpha);
    }
#endif
    // Unused by the report modes' alpha blending; written so every output is defined.
    Transmittance = vec4(1.0 - Color.a);
}
