// G-buffer pass: albedo (optionally patterned), specular, normal, emissive.
uniform vec3 Albedo;       // linear RGB
uniform vec3 Albedo2;      // second colour of a pattern
uniform float Specular;    // 0..1
uniform float Emissive;    // added as albedo * Emissive in the composite
// Patterns are laid in the node's own frame (not absolute world coordinates), so they
// stay exact when a scene is far from the origin or rendered camera-relative.
//
// Pattern, UseBaseColorMap, UseNormalMap and TexcoordsFromTop are options: each draw is
// shaded by this program's variant with the node's values as constants
// (ShaderProgram::variant_for), since llvmpipe runs both sides of a branch on a uniform
// and a plain wall paid for three patterns and two texture lookups it did not use.
#pragma option Pattern
#pragma option UseBaseColorMap
#pragma option UseNormalMap
#pragma option TexcoordsFromTop
#ifdef OPTION_Pattern
const int Pattern = OPTION_Pattern;
#else
uniform int Pattern;       // 0 plain, 1 XZ checker, 2 horizontal bands, 3 texcoord tiles,
                           // each box-filtered over the pixel
#endif
uniform float PatternScale;
// A base colour texture (sRGB, sampled as linear) multiplying the albedo, for loaded
// models. A texture's v = 0 is the image's bottom row (Texture::from_image), as in
// OBJ files; glTF's v = 0 is the top row, so glTF models set TexcoordsFromTop.
uniform sampler2D BaseColorMap;
#ifdef OPTION_UseBaseColorMap
const int UseBaseColorMap = OPTION_UseBaseColorMap;
#else
uniform int UseBaseColorMap;
#endif
#ifdef OPTION_TexcoordsFromTop
const int TexcoordsFromTop = OPTION_TexcoordsFromTop;
#else
uniform int TexcoordsFromTop;
#endif
// A tangent-space normal map (linear RGB, +Y up) for loaded models. The tangent frame
// is the mesh's stored one (glTF's TANGENT, or MikkTSpace's where the file has none:
// framework/src/gltf_model/tangents.rs) where it has one; else it comes from
// screen-space derivatives of the position and the texture coordinates (the
// "cotangent frame", Schüler 2013).
uniform sampler2D NormalMap;
#ifdef OPTION_UseNormalMap
const int UseNormalMap = OPTION_UseNormalMap;
#else
uniform int UseNormalMap;
#endif
uniform float NormalScale;

#ifdef PBR_MATERIAL
// glTF 2.0's metallic-roughness material (the models' program): the factors times
// their textures, each texture optional (a white 1x1 texture stands in). Written as
// gbuffer_read.glsl's third layout.
uniform float Metallic;
uniform float Roughness;
uniform float OcclusionStrength;
uniform vec3 EmissiveColor;                // linear, the factor (times its strength)
uniform sampler2D MetallicRoughnessMap;    // linear: G roughness, B metalness
uniform sampler2D OcclusionMap;            // linear: R
uniform sampler2D EmissiveMap;             // sRGB
#endif

#include "common/filtered_patterns.glsl"

in vec3 WorldPosition;
in vec3 ObjectOffset;
in vec3 WorldNormal;
in vec4 WorldTangent; // xyz zero where the mesh stores none; w the bitangent's sign
in vec2 Uv;

layout(location = 0) out vec4 AlbedoSpecular;
layout(location = 1) out vec4 NormalEmissive;
#ifdef PBR_MATERIAL
layout(location = 2) out vec4 Material;
#endif

vec3 normal_mapped(vec3 n, vec2 uv)
{
    vec3 m = texture(NormalMap, uv).xyz * 2.0 - 1.0; // in uniform control flow
    m.xy *= NormalScale;
    if (dot(WorldTangent.xyz, WorldTangent.xyz) > 0.0) {
        // The stored frame, made orthogonal to the interpolated normal (MikkTSpace's
        // reading: the bitangent from the normal and the tangent, not interpolated).
        vec3 t = normalize(WorldTangent.xyz - n * dot(n, WorldTangent.xyz));
        vec3 b = cross(n, t) * (WorldTangent.w < 0.0 ? -1.0 : 1.0);
        vec3 stored = mat3(t, b, n) * m;
        return dot(stored, stored) > 0.0 ? normalize(stored) : n;
    }
    vec3 dp1 = dFdx(WorldPosition);
    vec3 dp2 = dFdy(WorldPosition);
    vec2 duv1 = dFdx(uv);
    vec2 duv2 = dFdy(uv);
    vec3 dp2perp = cross(dp2, n);
    vec3 dp1perp = cross(n, dp1);
    vec3 t = dp2perp * duv1.x + dp1perp * duv2.x;
    vec3 b = dp2perp * duv1.y + dp1perp * duv2.y;
    float scale = max(dot(t, t), dot(b, b));
    if (!(scale > 1e-30)) {
        return n; // no texture-coordinate change across the pixel: no frame to map in
    }
    mat3 tbn = mat3(t * inversesqrt(scale), b * inversesqrt(scale), n);
    vec3 mapped = tbn * m;
    return dot(mapped, mapped) > 0.0 ? normalize(mapped) : n;
}

void main()
{
    // Each pattern averaged over the pixel (filtered_patterns.glsl); `Pattern` is a
    // uniform, so the derivatives inside the branches are in uniform control flow.
    float t = 0.0;
    if (Pattern == 1) {
        t = filtered_checker(ObjectOffset.xz * PatternScale);
    } else if (Pattern == 2) {
        t = filtered_bands(ObjectOffset.y * PatternScale);
    } else if (Pattern == 3) {
        t = filtered_checker(Uv * PatternScale);
    }
    vec3 albedo = mix(Albedo, Albedo2, t);
    vec2 uv = TexcoordsFromTop != 0 ? vec2(Uv.x, 1.0 - Uv.y) : Uv;
    if (UseBaseColorMap != 0) {
        albedo *= texture(BaseColorMap, uv).rgb;
    }
    vec3 n = normalize(WorldNormal);
    if (UseNormalMap != 0) {
        n = normal_mapped(n, uv);
    }
#ifdef PBR_MATERIAL
    vec3 mr = texture(MetallicRoughnessMap, uv).rgb;
    float occlusion = mix(1.0, texture(OcclusionMap, uv).r, OcclusionStrength);
    vec3 emission = EmissiveColor * texture(EmissiveMap, uv).rgb;
    AlbedoSpecular = vec4(albedo, clamp(Roughness * mr.g, 0.0, 1.0));
    NormalEmissive = vec4(n, -1.0 - clamp(occlusion, 0.0, 1.0));
    Material = vec4(emission, clamp(Metallic * mr.b, 0.0, 1.0));
#else
    AlbedoSpecular = vec4(albedo, Specular);
    NormalEmissive = vec4(n, Emissive);
#endif
}
