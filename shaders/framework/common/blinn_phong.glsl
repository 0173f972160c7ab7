// One point light on a surface: Lambert diffuse plus a Blinn-Phong highlight, with the
// framework's falloff. Shared by the deferred composite and the forward reference the
// tests compare it with.
#include "point_light.glsl"

// Over a patch of radius `patch` around p (light_attenuation_over); 0 for a point.
vec3 point_light_over(vec3 n, vec3 p, vec3 eye, vec3 albedo, float specular, vec3 light_position, vec3 light_color, float light_radius, float patch)
{
    vec3 to_light = light_position - p;
    float d = length(to_light);
    vec3 l = to_light / max(d, 1e-6);
    vec3 v = normalize(eye - p);
    vec3 h = normalize(l + v);
    float ndotl = max(dot(n, l), 0.0);
    float spec = specular * pow(max(dot(n, h), 0.0), 48.0) * step(0.0, ndotl);
    return light_color * light_attenuation_over(d, light_radius, patch) * (albedo * ndotl + vec3(spec));
}

vec3 point_light(vec3 n, vec3 p, vec3 eye, vec3 albedo, float specular, vec3 light_position, vec3 light_color, float light_radius)
{
    return point_light_over(n, p, eye, albedo, specular, light_position, light_color, light_radius, 0.0);
}
