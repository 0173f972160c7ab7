// One point light on a surface: Lambert diffuse plus a Blinn-Phong highlight, with the
// framework's falloff. Shared by the deferred composite, the lamp correction and the
// forward reference the tests compare them with.
#include "point_light.glsl"

// The highlight's lobe, (n.h)^48, by squarings: six products where pow() is a logarithm
// and an exponential (on llvmpipe a polynomial each), for every light of every pixel,
// and twice a lamp in the lamp correction.
float blinn_phong_lobe(float n_dot_h)
{
    float x = max(n_dot_h, 0.0);
    float x3 = x * x * x;
    float x6 = x3 * x3;
    float x12 = x6 * x6;
    float x24 = x12 * x12;
    return x24 * x24;
}

// Over a patch of radius `patch` around p (light_attenuation_over; 0 for a point), seen
// along the unit vector v from p toward the eye (one for all the lights of a point).
vec3 point_light_toward(vec3 n, vec3 p, vec3 v, vec3 albedo, float specular, vec3 light_position, vec3 light_color, float light_radius, float patch)
{
    vec3 to_light = light_position - p;
    float d = length(to_light);
    vec3 l = to_light / max(d, 1e-6);
    vec3 h = normalize(l + v);
    float ndotl = max(dot(n, l), 0.0);
    float spec = specular * blinn_phong_lobe(dot(n, h)) * step(0.0, ndotl);
    return light_color * light_attenuation_over(d, light_radius, patch) * (albedo * ndotl + vec3(spec));
}

vec3 point_light(vec3 n, vec3 p, vec3 eye, vec3 albedo, float specular, vec3 light_position, vec3 light_color, float light_radius)
{
    return point_light_toward(n, p, normalize(eye - p), albedo, specular, light_position, light_color, light_radius, 0.0);
}
