// Reading the G-buffer in a screen pass: 2D textures, or when LAYERED 2D arrays with one
// layer per view (read at this view's layer).
#include "views_fragment.glsl"
#include "depth.glsl"

#ifdef LAYERED
#define GBUFFER_SAMPLER sampler2DArray
vec4 gbuffer_fetch(sampler2DArray s, ivec2 texel)
{
    return texelFetch(s, ivec3(texel, ViewLayer), 0);
}
#else
#define GBUFFER_SAMPLER sampler2D
vec4 gbuffer_fetch(sampler2D s, ivec2 texel)
{
    return texelFetch(s, texel, 0);
}
#endif

uniform GBUFFER_SAMPLER AlbedoSpecular;        // rgb albedo, a specular strength
uniform GBUFFER_SAMPLER NormalEmissive;        // xyz world normal, w emissive scale
uniform GBUFFER_SAMPLER Depth;                 // window-space depth, reversed (depth.glsl)
uniform vec2 InvResolution;                    // 1 / target size in pixels
uniform mat4 ViewProjectionInverse PER_VIEW;   // automatic: clip -> world
uniform vec3 ViewPosition PER_VIEW;            // automatic

// The world position of the pixel at window coordinates `frag` with NDC depth `ndc_z`.
vec3 world_position(vec2 frag, float ndc_z)
{
    vec4 ndc = vec4(frag * InvResolution * 2.0 - 1.0, ndc_z, 1.0);
    vec4 world = ViewProjectionInverse THIS_VIEW * ndc;
    return world.xyz / world.w;
}

#ifdef PBR_SURFACES
// A scene with models has a third target, and the models' surfaces are glTF's
// metallic-roughness ones, written by gbuffer.fs with PBR_MATERIAL:
//   AlbedoSpecular  rgb base colour,  a roughness
//   NormalEmissive  xyz normal,       w = -1 - occlusion (negative: this kind of surface)
//   Material        rgb emission,     a metalness
// The other surfaces keep their two targets as they are (w >= 0) and leave the third
// unwritten.
uniform GBUFFER_SAMPLER Material;

struct MetallicRoughness {
    vec3 base;
    float roughness;
    float metallic;
    float occlusion;
    vec3 emission;
};

// Whether this pixel is such a surface. A program built with PBR_ONLY too is drawn only
// where the G-buffer's stencil marks them (DeferredRenderer), and knows it.
bool is_metallic_roughness(vec4 normal_emissive)
{
#ifdef PBR_ONLY
    return true;
#else
    return normal_emissive.w < 0.0;
#endif
}

MetallicRoughness metallic_roughness(vec4 albedo_spec, vec4 normal_emissive, ivec2 texel)
{
    vec4 material = gbuffer_fetch(Material, texel);
    return MetallicRoughness(albedo_spec.rgb, albedo_spec.a, material.a,
        clamp(-1.0 - normal_emissive.w, 0.0, 1.0), material.rgb);
}
#endif
