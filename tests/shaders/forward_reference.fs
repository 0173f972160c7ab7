// The deferred pipeline's lighting computed directly, in one pass: ambient from the sky
// by normal, one point light (the same shared function), emissive. What the test checks
// is the deferred plumbing: G-buffer packing, position reconstruction, accumulation.
#include "../../shaders/framework/common/sky.glsl"
#include "../../shaders/framework/common/blinn_phong.glsl"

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
    vec3 lit = point_light(n, WorldPosition, ViewPosition, Albedo, Specular, LightPosition, LightColor, LightRadius);
    Color = vec4(Albedo * (AmbientScale * sky_ambient(n) + Emissive) + lit, 1.0);
}
