// The point lights of one draw of the deferred composite (framework/src/render/
// light_batches.rs: the lights whose rectangle reaches the draw's tile), summed on the
// surface the pixel's G-buffer holds. MAX_LIGHTS: defined by the program's loader,
// light_batches::MAX_LIGHTS.
#include "blinn_phong.glsl"
#ifdef PBR_SURFACES
#include "ggx.glsl"
#endif

uniform int LightCount;
uniform vec3 LightPosition[MAX_LIGHTS];
uniform vec3 LightColor[MAX_LIGHTS];    // colour * intensity
uniform float LightRadius[MAX_LIGHTS];

// The framework's surface (Blinn-Phong): albedo and specular strength.
vec3 point_lights(vec3 n, vec3 p, vec3 eye, vec4 albedo_spec)
{
    vec3 lit = vec3(0.0);
    vec3 v = normalize(eye - p);
    for (int i = 0; i < LightCount; ++i) {
        // A light whose rectangle only shares this pixel's tile adds nothing: its
        // falloff is zero from its radius on.
        vec3 to_light = LightPosition[i] - p;
        if (dot(to_light, to_light) >= LightRadius[i] * LightRadius[i]) {
            continue;
        }
        lit += point_light_toward(n, p, v, albedo_spec.rgb, albedo_spec.a, LightPosition[i], LightColor[i], LightRadius[i], 0.0);
    }
    return lit;
}

#ifdef PBR_SURFACES
// A metallic-roughness surface: the GGX lobe and the diffuse it leaves, under the same
// falloff.
vec3 point_lights_ggx(vec3 base, float metallic, float roughness, vec3 n, vec3 p, vec3 v)
{
    vec3 lit = vec3(0.0);
    for (int i = 0; i < LightCount; ++i) {
        vec3 to_light = LightPosition[i] - p;
        float d = length(to_light);
        if (d >= LightRadius[i]) {
            continue;
        }
        vec3 light = LightColor[i] * light_attenuation(d, LightRadius[i]);
        lit += ggx_point_light(base, metallic, roughness, n, v, to_light / max(d, 1e-6), light);
    }
    return lit;
}
#endif
