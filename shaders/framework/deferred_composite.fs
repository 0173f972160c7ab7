// Composite: ambient + accumulated lights + emissive, and the sky where nothing was
// drawn, into an HDR target.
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
// their physical strength, times the occlusion, plus its emission. With PBR_ONLY the
// program shades only those (drawn where the G-buffer's stencil marks them, after the
// program without PBR_SURFACES drew the rest: DeferredRenderer::composite_with).
#include "common/gbuffer_read.glsl"
#include "common/sky.glsl"
#ifdef PBR_SURFACES
#include "common/image_lighting.glsl"
#endif

uniform GBUFFER_SAMPLER LightAccumulation; // only when HasLights != 0
// Constants in the variants the renderer draws with (HAS_LIGHTS, SKY_FROM_MAP): a frame
// without lights, or without an environment map, pays for neither's lookups.
#ifdef HAS_LIGHTS
const int HasLights = HAS_LIGHTS;
#else
uniform int HasLights;
#endif
uniform float AmbientScale;

in vec2 Uv;
layout(location = 0) out vec4 Color;
#ifdef LOOKUP_MAPS
layout(location = 1) out vec4 LookupAlbedo;
layout(location = 2) out vec4 LookupNormal;
layout(location = 3) out vec4 LookupUnlit;
#endif

void main()
{
    ivec2 texel = ivec2(gl_FragCoord.xy);
    float depth = gbuffer_fetch(Depth, texel).r;
#ifdef LOOKUP_MAPS
    LookupAlbedo = vec4(0.0);
    LookupNormal = vec4(0.0);
    LookupUnlit = vec4(0.0);
#endif
#ifndef PBR_ONLY
    if (depth_is_background(depth)) {
        vec3 dir = normalize(world_position(gl_FragCoord.xy, NDC_FAR) - ViewPosition THIS_VIEW);
        Color = vec4(sky_radiance(dir), 1.0);
#ifdef LOOKUP_MAPS
        LookupUnlit = vec4(Color.rgb, 0.0);
#endif
        return;
    }
#endif
    vec4 albedo_spec = gbuffer_fetch(AlbedoSpecular, texel);
    vec4 normal_emissive = gbuffer_fetch(NormalEmissive, texel);
    vec3 n = normalize(normal_emissive.xyz);
    vec3 lit = HasLights != 0 ? gbuffer_fetch(LightAccumulation, texel).rgb : vec3(0.0);
    vec3 p = world_position(gl_FragCoord.xy, depth_to_ndc(depth));
    vec4 lookup_albedo = albedo_spec;
#ifdef PBR_SURFACES
    vec3 unlit;
    if (is_metallic_roughness(normal_emissive)) {
        MetallicRoughness m = metallic_roughness(albedo_spec, normal_emissive, texel);
        vec3 v = normalize(ViewPosition THIS_VIEW - p);
        unlit = image_lighting(m.base, m.metallic, m.roughness, m.occlusion, n, v) + m.emission;
        // The lamp correction re-lights stale faces with the framework's Blinn-Phong:
        // the diffuse colour and a highlight weight stand in for the surface there.
        lookup_albedo = vec4(m.base * (1.0 - m.metallic), (1.0 - m.roughness) * (1.0 - m.roughness));
    } else {
        unlit = albedo_spec.rgb * (AmbientScale * sky_ambient(n) + normal_emissive.w);
    }
#else
    vec3 unlit = albedo_spec.rgb * (AmbientScale * sky_ambient(n) + normal_emissive.w);
#endif
    Color = vec4(unlit + lit, 1.0);
#ifdef LOOKUP_MAPS
    LookupAlbedo = lookup_albedo;
    LookupNormal = vec4(n, 1.0);
    LookupUnlit = vec4(unlit, length(p - ViewPosition THIS_VIEW));
#endif
}
