// Light pass: one point light, added into the accumulation target (Blinn-Phong).
#include "common/gbuffer_read.glsl"
#include "common/point_light.glsl"

uniform vec3 ViewPosition;  // automatic
uniform vec3 LightPosition;
uniform vec3 LightColor;    // colour * intensity
uniform float LightRadius;

in vec2 Uv;
layout(location = 0) out vec4 Radiance;

void main()
{
    float depth = texelFetch(Depth, ivec2(gl_FragCoord.xy), 0).r;
    if (depth >= 1.0) {
        discard;
    }
    vec4 albedo_spec = texelFetch(AlbedoSpecular, ivec2(gl_FragCoord.xy), 0);
    vec3 n = normalize(texelFetch(NormalEmissive, ivec2(gl_FragCoord.xy), 0).xyz);
    vec3 p = world_position(gl_FragCoord.xy, depth);
    vec3 to_light = LightPosition - p;
    float d = length(to_light);
    vec3 l = to_light / max(d, 1e-6);
    vec3 v = normalize(ViewPosition - p);
    vec3 h = normalize(l + v);
    float ndotl = max(dot(n, l), 0.0);
    float spec = albedo_spec.a * pow(max(dot(n, h), 0.0), 48.0) * step(0.0, ndotl);
    vec3 radiance = LightColor * light_attenuation(d, LightRadius);
    Radiance = vec4(radiance * (albedo_spec.rgb * ndotl + vec3(spec)), 0.0);
}
