// Composite: ambient + the point lights + emissive, and the sky where nothing was drawn,
// into an HDR target. Drawn by rectangles (screen_rect.vs): a view's tiles, each with
// the lights that reach it (common/point_lights.glsl; framework/src/render/
// light_batches.rs), so a pixel reads the G-buffer once for its whole shading. With
// LIGHTS_ONLY, the lights of a tile beyond one draw's MAX_LIGHTS, added by the blend.
//
// Where the target shares the G-buffer's depth, the sky and the surfaces are drawn apart,
// each where the depth test lets it (DeferredRenderer::composite_with): SKY_ONLY over
// the background, SURFACES_ONLY over what was drawn. llvmpipe runs both sides of a
// branch for every pixel, so one program for both made every surface pixel pay for
// the sky too (a fifth of the main view's composite; docs/notebook.md, "eleventh
// pass").
//
// With LOOKUP_MAPS (a reflection probe whose sampler corrects its map for the lamps'
// change since the capture, common/lamp_correction.glsl) the surface the lamps light is
// also written to three more targets, the probe's lookup maps: albedo and specular
// strength; the normal and a coverage of 1; the radiance without the point lights and
// the distance from the probe's centre times that coverage. The sky writes zeros to the
// surface's channels (its radiance to the unlit one), so that their mip levels average
// the surface alone: the normal by its direction, the distance divided by the averaged
// coverage.
//
// With PBR_SURFACES (a scene with models: the G-buffer's third target, gbuffer_read.glsl)
// a metallic-roughness surface is lit by the environment instead
// (common/image_lighting.glsl): no ambient scale, the specular lobe and the diffuse at
// their physical strength, times the occlusion, plus its emission, and by the lights'
// GGX lobes. With PBR_ONLY the program shades only those (drawn where the G-buffer's
// stencil marks them, after the program without PBR_SURFACES drew the rest:
// DeferredRenderer::composite_pass).
#include "common/gbuffer_read.glsl"
#include "common/sky.glsl"
#include "common/point_lights.glsl"
#ifdef PBR_SURFACES
#include "common/image_lighting.glsl"
#endif

uniform float AmbientScale;

layout(location = 0) out vec4 Color;
#ifdef LOOKUP_MAPS
layout(location = 1) out vec4 LookupAlbedo;
layout(location = 2) out vec4 LookupNormal;
layout(location = 3) out vec4 LookupUnlit;
#endif

// The sky along this pixel's ray, and what the lookup maps keep of it.
void shade_sky()
{
#ifdef LIGHTS_ONLY
    Color = vec4(0.0);
#else
    vec3 dir = normalize(world_position(gl_FragCoord.xy, NDC_FAR) - ViewPosition THIS_VIEW);
    Color = vec4(sky_radiance(dir), 1.0);
#ifdef LOOKUP_MAPS
    LookupUnlit = vec4(Color.rgb, 0.0);
#endif
#endif
}

void main()
{
#ifdef LOOKUP_MAPS
    LookupAlbedo = vec4(0.0);
    LookupNormal = vec4(0.0);
    LookupUnlit = vec4(0.0);
#endif
#ifdef SKY_ONLY
    shade_sky();
#else
    ivec2 texel = ivec2(gl_FragCoord.xy);
    float depth = gbuffer_fetch(Depth, texel).r;
#if !defined(PBR_ONLY) && !defined(SURFACES_ONLY)
    if (depth_is_background(depth)) {
        shade_sky();
        return;
    }
#endif
    vec4 albedo_spec = gbuffer_fetch(AlbedoSpecular, texel);
    vec4 normal_emissive = gbuffer_fetch(NormalEmissive, texel);
    vec3 n = normalize(normal_emissive.xyz);
    vec3 p = world_position(gl_FragCoord.xy, depth_to_ndc(depth));
    vec3 eye = ViewPosition THIS_VIEW;
    vec4 lookup_albedo = albedo_spec;
    vec3 unlit;
    vec3 lit;
#ifdef PBR_SURFACES
    if (is_metallic_roughness(normal_emissive)) {
        MetallicRoughness m = metallic_roughness(albedo_spec, normal_emissive, texel);
        vec3 v = normalize(eye - p);
        lit = point_lights_ggx(m.base, m.metallic, m.roughness, n, p, v);
#ifndef LIGHTS_ONLY
        unlit = image_lighting(m.base, m.metallic, m.roughness, m.occlusion, n, v) + m.emission;
#endif
        // The lamp correction re-lights stale faces with the framework's Blinn-Phong:
        // the diffuse colour and a highlight weight stand in for the surface there.
        lookup_albedo = vec4(m.base * (1.0 - m.metallic), (1.0 - m.roughness) * (1.0 - m.roughness));
    } else
#endif
    {
        lit = point_lights(n, p, eye, albedo_spec);
#ifndef LIGHTS_ONLY
        unlit = albedo_spec.rgb * (AmbientScale * sky_ambient(n) + normal_emissive.w);
#endif
    }
#ifdef LIGHTS_ONLY
    // Added to what the composite wrote; the lookup maps keep theirs (zeros added).
    Color = vec4(lit, 0.0);
#else
    Color = vec4(unlit + lit, 1.0);
#ifdef LOOKUP_MAPS
    LookupAlbedo = lookup_albedo;
    LookupNormal = vec4(n, 1.0);
    LookupUnlit = vec4(unlit, length(p - eye));
#endif
#endif
#endif
}
