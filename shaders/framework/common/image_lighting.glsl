// Metallic-roughness surfaces (glTF 2.0's model) lit by their world: the prefiltered
// specular map and the split-sum table for the specular lobe, nine spherical-harmonic
// coefficients for the diffuse, and the energy a single scattering loses given back
// (Fdez-Aguera 2019, "A Multiple-Scattering Microfacet Model for Real-Time Image-based
// Lighting"). In a constant white sky every such surface of base colour 1 is as bright
// as the sky, whatever its roughness and metalness: the white furnace test.
// The resources: framework/src/render/image_lighting/.
#include "ggx.glsl"

uniform samplerCube SpecularMap;  // level k: roughness k / SpecularLevels
uniform float SpecularLevels;     // the last level the roughness reaches
uniform sampler2D BrdfTable;      // (A, B): n.v across, roughness up
uniform float BrdfTableSize;
uniform vec3 IrradianceSh[9];     // the white diffuse surface's radiance, by normal

vec3 sh_irradiance(vec3 n)
{
    vec3 e = IrradianceSh[0] * 0.282095
        + IrradianceSh[1] * (0.488603 * n.y)
        + IrradianceSh[2] * (0.488603 * n.z)
        + IrradianceSh[3] * (0.488603 * n.x)
        + IrradianceSh[4] * (1.092548 * n.x * n.y)
        + IrradianceSh[5] * (1.092548 * n.y * n.z)
        + IrradianceSh[6] * (0.315392 * (3.0 * n.z * n.z - 1.0))
        + IrradianceSh[7] * (1.092548 * n.x * n.z)
        + IrradianceSh[8] * (0.546274 * (n.x * n.x - n.y * n.y));
    return max(e, vec3(0.0));
}

// The table's texels hold n.v at their centres and roughness 0 and 1 in the end rows.
vec2 split_sum(float n_dot_v, float roughness)
{
    float v = (roughness * (BrdfTableSize - 1.0) + 0.5) / BrdfTableSize;
    return textureLod(BrdfTable, vec2(n_dot_v, v), 0.0).xy;
}

// The light a surface sends toward v from the whole environment.
vec3 image_lighting(vec3 base, float metallic, float roughness, float occlusion, vec3 n, vec3 v)
{
    float n_dot_v = clamp(dot(n, v), 1e-4, 1.0);
    vec3 f0 = mix(vec3(0.04), base, metallic);
    vec2 ab = split_sum(n_dot_v, roughness);
    vec3 single = f0 * ab.x + ab.y;           // F_ss E_ss
    float lost = 1.0 - (ab.x + ab.y);         // E_ms = 1 - E_ss
    vec3 f_avg = f0 + (1.0 - f0) / 21.0;
    vec3 multiple = single * f_avg / (1.0 - lost * f_avg) * lost; // F_ms E_ms
    vec3 kd = base * (1.0 - metallic) * (1.0 - single - multiple);
    vec3 r = reflect(-v, n);
    vec3 specular = textureLod(SpecularMap, r, roughness * SpecularLevels).rgb;
    return occlusion * (single * specular + (multiple + kd) * sh_irradiance(n));
}
