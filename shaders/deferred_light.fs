// Light pass: one point light, added into the accumulation target (Blinn-Phong).
#include "common/gbuffer_read.glsl"
#include "common/blinn_phong.glsl"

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
    vec3 lit = point_light(n, p, ViewPosition, albedo_spec.rgb, albedo_spec.a, LightPosition, LightColor, LightRadius);
    Radiance = vec4(lit, 0.0);
}
