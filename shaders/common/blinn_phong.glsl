// One point light on a surface: Lambert diffuse plus a Blinn-Phong highlight, with the
// framework's falloff. Shared by the deferred light pass and the forward reference the
// tests compare it with.
#include "point_light.glsl"

vec3 point_light(vec3 n, vec3 p, vec3 eye, vec3 albedo, float specular, vec3 light_position, vec3 light_color, float light_radius)
{
    vec3 to_light = light_position - p;
    float d = length(to_light);
    vec3 l = to_light / max(d, 1e-6);
    vec3 v = normalize(eye - p);
    vec3 h = normalize(l + v);
    float ndotl = max(dot(n, l), 0.0);
    float spec = specular * pow(max(dot(n, h), 0.0), 48.0) * step(0.0, ndotl);
    return light_color * light_attenuation(d, light_radius) * (albedo * ndotl + vec3(spec));
}
