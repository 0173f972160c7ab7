// Composite: ambient + accumulated lights + emissive, and the sky where nothing was
// drawn, into an HDR target.
#include "common/gbuffer_read.glsl"
#include "common/sky.glsl"

uniform GBUFFER_SAMPLER LightAccumulation; // only when HasLights != 0
uniform int HasLights;
uniform float AmbientScale;

in vec2 Uv;
layout(location = 0) out vec4 Color;

void main()
{
    ivec2 texel = ivec2(gl_FragCoord.xy);
    float depth = gbuffer_fetch(Depth, texel).r;
    if (depth_is_background(depth)) {
        vec3 dir = normalize(world_position(gl_FragCoord.xy, NDC_FAR) - ViewPosition THIS_VIEW);
        Color = vec4(sky_radiance(dir), 1.0);
        return;
    }
    vec3 albedo = gbuffer_fetch(AlbedoSpecular, texel).rgb;
    vec4 normal_emissive = gbuffer_fetch(NormalEmissive, texel);
    vec3 n = normalize(normal_emissive.xyz);
    vec3 lit = HasLights != 0 ? gbuffer_fetch(LightAccumulation, texel).rgb : vec3(0.0);
    vec3 color = albedo * (AmbientScale * sky_ambient(n) + normal_emissive.w) + lit;
    Color = vec4(color, 1.0);
}
