// Light pass: a batch of point lights (framework/src/render/light_batches.rs), each
// added to what the pixel's surface receives (Blinn-Phong), the sum written once into
// the accumulation target. One G-buffer read a pixel for the whole batch, where a draw a
// light read it (and blended) once a light.
#include "common/gbuffer_read.glsl"
#include "common/blinn_phong.glsl"
#ifdef PBR_SURFACES
#include "common/ggx.glsl"
#endif

// MAX_LIGHTS: defined by the program's loader, light_batches::MAX_LIGHTS.
uniform int LightCount;
uniform vec3 LightPosition[MAX_LIGHTS];
uniform vec3 LightColor[MAX_LIGHTS];    // colour * intensity
uniform float LightRadius[MAX_LIGHTS];

layout(location = 0) out vec4 Radiance;

void main()
{
    ivec2 texel = ivec2(gl_FragCoord.xy);
    float depth = gbuffer_fetch(Depth, texel).r;
    if (depth_is_background(depth)) {
        discard;
    }
    vec4 albedo_spec = gbuffer_fetch(AlbedoSpecular, texel);
    vec4 normal_emissive = gbuffer_fetch(NormalEmissive, texel);
    vec3 n = normalize(normal_emissive.xyz);
    vec3 p = world_position(gl_FragCoord.xy, depth_to_ndc(depth));
    vec3 eye = ViewPosition THIS_VIEW;
    vec3 lit = vec3(0.0);
#ifdef PBR_SURFACES
    // A metallic-roughness surface (gbuffer_read.glsl): the GGX lobe and the diffuse
    // it leaves, under the same falloff. With PBR_ONLY the program shades only those
    // (drawn where the stencil marks them; the program without PBR_SURFACES the rest).
    if (is_metallic_roughness(normal_emissive)) {
        MetallicRoughness m = metallic_roughness(albedo_spec, normal_emissive, texel);
        vec3 v = normalize(eye - p);
        for (int i = 0; i < LightCount; ++i) {
            vec3 to_light = LightPosition[i] - p;
            float d = length(to_light);
            if (d >= LightRadius[i]) {
                continue;
            }
            vec3 light = LightColor[i] * light_attenuation(d, LightRadius[i]);
            lit += ggx_point_light(m.base, m.metallic, m.roughness, n, v, to_light / max(d, 1e-6), light);
        }
        Radiance = vec4(lit, 0.0);
        return;
    }
#endif
    for (int i = 0; i < LightCount; ++i) {
        // A light whose rectangle only shares this pixel's tile adds nothing: its
        // falloff is zero from its radius on.
        vec3 to_light = LightPosition[i] - p;
        if (dot(to_light, to_light) >= LightRadius[i] * LightRadius[i]) {
            continue;
        }
        lit += point_light(n, p, eye, albedo_spec.rgb, albedo_spec.a, LightPosition[i], LightColor[i], LightRadius[i]);
    }
    Radiance = vec4(lit, 0.0);
}
