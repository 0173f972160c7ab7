// Light pass: one point light, added into the accumulation target (Blinn-Phong).
#include "common/gbuffer_read.glsl"
#include "common/blinn_phong.glsl"

uniform vec3 LightPosition;
uniform vec3 LightColor;    // colour * intensity
uniform float LightRadius;

layout(location = 0) out vec4 Radiance;

void main()
{
    ivec2 texel = ivec2(gl_FragCoord.xy);
    float depth = gbuffer_fetch(Depth, texel).r;
    if (depth_is_background(depth)) {
        discard;
    }
    vec4 albedo_spec = gbuffer_fetch(AlbedoSpecular, texel);
    vec3 n = normalize(gbuffer_fetch(NormalEmissive, texel).xyz);
    vec3 p = world_position(gl_FragCoord.xy, depth_to_ndc(depth));
    vec3 lit = point_light(n, p, ViewPosition THIS_VIEW, albedo_spec.rgb, albedo_spec.a, LightPosition, LightColor, LightRadius);
    Radiance = vec4(lit, 0.0);
}
