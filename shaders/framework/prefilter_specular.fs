// One face of one level of the prefiltered specular map (framework/src/render/
// image_lighting/mod.rs): the environment seen through the GGX lobe of the level's
// roughness, with the view along the normal (the split sum's usual assumption, n = v
// = r). Filtered importance sampling (Krivanek and Colbert 2008): each sample reads the
// environment's mip whose texel is as large as the sample's share of the lobe, so 64
// samples give a smooth lobe without the fireflies of point samples. Level 0 (roughness
// 0) is the environment itself, read at its texels' centres.
#include "common/ggx.glsl"

uniform samplerCube Environment;  // mipmapped
uniform vec3 FaceForward;
uniform vec3 FaceUp;
uniform float FaceSize;           // this level's
uniform float SourceSize;         // the environment's level 0
uniform float Roughness;          // perceptual; alpha = Roughness^2

in vec2 Uv;
layout(location = 0) out vec4 Color;

const uint SAMPLES = 64u;

void main()
{
    vec3 right = normalize(cross(FaceForward, FaceUp));
    vec3 up = cross(right, FaceForward);
    vec2 p = gl_FragCoord.xy / FaceSize * 2.0 - 1.0;
    vec3 n = normalize(FaceForward + p.x * right + p.y * up);
    if (Roughness <= 0.0) {
        Color = vec4(textureLod(Environment, n, 0.0).rgb, 1.0);
        return;
    }
    float alpha = Roughness * Roughness;
    mat3 frame = frame_about(n);
    float texel_solid_angle = 4.0 * GGX_PI / (6.0 * SourceSize * SourceSize);
    vec3 sum = vec3(0.0);
    float weight = 0.0;
    for (uint k = 0u; k < SAMPLES; ++k) {
        vec3 h = frame * ggx_half_vector(hammersley(k, SAMPLES), alpha);
        float n_dot_h = dot(n, h);
        vec3 l = 2.0 * n_dot_h * h - n;
        float n_dot_l = dot(n, l);
        if (n_dot_l <= 0.0) {
            continue;
        }
        // pdf of l = D (n.h) / (4 v.h), and v = n.
        float pdf = ggx_distribution(n_dot_h, alpha) * 0.25;
        float sample_solid_angle = 1.0 / (float(SAMPLES) * pdf + 1e-6);
        float lod = 0.5 * log2(sample_solid_angle / texel_solid_angle) + 1.0;
        sum += textureLod(Environment, l, max(lod, 0.0)).rgb * n_dot_l;
        weight += n_dot_l;
    }
    Color = vec4(sum / max(weight, 1e-6), 1.0);
}
