// The GGX microfacet pieces shared by the specular prefilter, the image-based lighting
// and the point lights on metallic-roughness surfaces. The CPU twin of the split-sum
// table is framework/src/render/image_lighting/brdf_table.rs.
const float GGX_PI = 3.14159265358979;

// Point k of an n-point Hammersley set (the radical inverse in base 2 by bit swaps:
// GLSL 3.30 has no bitfieldReverse).
vec2 hammersley(uint k, uint n)
{
    uint b = k;
    b = (b << 16u) | (b >> 16u);
    b = ((b & 0x55555555u) << 1u) | ((b & 0xAAAAAAAAu) >> 1u);
    b = ((b & 0x33333333u) << 2u) | ((b & 0xCCCCCCCCu) >> 2u);
    b = ((b & 0x0F0F0F0Fu) << 4u) | ((b & 0xF0F0F0F0u) >> 4u);
    b = ((b & 0x00FF00FFu) << 8u) | ((b & 0xFF00FF00u) >> 8u);
    return vec2(float(k) / float(n), float(b) * 2.3283064365386963e-10);
}

// A half vector about +Z from the GGX distribution of roughness alpha.
vec3 ggx_half_vector(vec2 xi, float alpha)
{
    float a2 = alpha * alpha;
    float phi = 2.0 * GGX_PI * xi.x;
    float cos_theta = sqrt(max((1.0 - xi.y) / (1.0 + (a2 - 1.0) * xi.y), 0.0));
    float sin_theta = sqrt(max(1.0 - cos_theta * cos_theta, 0.0));
    return vec3(sin_theta * cos(phi), sin_theta * sin(phi), cos_theta);
}

// The distribution of normals.
float ggx_distribution(float n_dot_h, float alpha)
{
    float a2 = alpha * alpha;
    float d = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
    return a2 / (GGX_PI * d * d);
}

// The height-correlated Smith visibility G / (4 (n.v)(n.l)).
float ggx_visibility(float n_dot_v, float n_dot_l, float alpha)
{
    float a2 = alpha * alpha;
    float gv = n_dot_l * sqrt(n_dot_v * n_dot_v * (1.0 - a2) + a2);
    float gl = n_dot_v * sqrt(n_dot_l * n_dot_l * (1.0 - a2) + a2);
    return 0.5 / max(gv + gl, 1e-12);
}

// An orthonormal frame with n as its third axis.
mat3 frame_about(vec3 n)
{
    vec3 a = abs(n.y) < 0.999 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
    vec3 t = normalize(cross(a, n));
    return mat3(t, cross(n, t), n);
}

// One point light on a metallic-roughness surface (the framework's light units: colour x falloff is
// what a white Lambertian surface facing the light reflects, as in blinn_phong.glsl).
vec3 ggx_point_light(vec3 base, float metallic, float roughness, vec3 n, vec3 v, vec3 l, vec3 light)
{
    float n_dot_l = dot(n, l);
    if (n_dot_l <= 0.0) {
        return vec3(0.0);
    }
    // A mirror's highlight of a point is a point: keep the lobe a few pixels wide.
    float alpha = max(roughness * roughness, 0.002);
    vec3 h = normalize(l + v);
    float n_dot_v = clamp(dot(n, v), 1e-4, 1.0);
    vec3 f0 = mix(vec3(0.04), base, metallic);
    vec3 fresnel = f0 + (1.0 - f0) * pow(1.0 - clamp(dot(v, h), 0.0, 1.0), 5.0);
    vec3 specular = fresnel * (GGX_PI * ggx_distribution(max(dot(n, h), 0.0), alpha)
        * ggx_visibility(n_dot_v, n_dot_l, alpha));
    vec3 diffuse = base * (1.0 - metallic) * (1.0 - fresnel);
    return light * n_dot_l * (diffuse + specular);
}
