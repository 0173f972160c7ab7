// The deferred pipeline's lighting, computed directly: ambient from the sky by normal,
// one point light (Blinn-Phong), emissive. Must agree with deferred_light.fs and
// deferred_composite.fs.
#include "../../shaders/common/sky.glsl"
#include "../../shaders/common/point_light.glsl"

uniform vec3 Albedo;
uniform float Specular;
uniform float Emissive;
uniform float AmbientScale;
uniform vec3 ViewPosition;
uniform vec3 LightPosition;
uniform vec3 LightColor;
uniform float LightRadius;

in vec3 WorldPosition;
in vec3 WorldNormal;
in vec2 Uv;
layout(location = 0) out vec4 Color;

void main()
{
    vec3 n = normalize(WorldNormal);
    vec3 to_light = LightPosition - WorldPosition;
    float d = length(to_light);
    vec3 l = to_light / max(d, 1e-6);
    vec3 v = normalize(ViewPosition - WorldPosition);
    vec3 h = normalize(l + v);
    float ndotl = max(dot(n, l), 0.0);
    float spec = Specular * pow(max(dot(n, h), 0.0), 48.0) * step(0.0, ndotl);
    vec3 lit = LightColor * light_attenuation(d, LightRadius) * (Albedo * ndotl + vec3(spec));
    Color = vec4(Albedo * (AmbientScale * sky_ambient(n) + Emissive) + lit, 1.0);
}
