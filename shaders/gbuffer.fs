// G-buffer pass: albedo (optionally patterned), specular, normal, emissive.
uniform vec3 Albedo;       // linear RGB
uniform vec3 Albedo2;      // second colour of a pattern
uniform float Specular;    // 0..1
uniform float Emissive;    // added as albedo * Emissive in the composite
// Patterns are laid in the node's own frame (not absolute world coordinates), so they
// stay exact when a scene is far from the origin or rendered camera-relative.
uniform int Pattern;       // 0 plain, 1 XZ checker, 2 horizontal bands, 3 texcoord tiles
uniform float PatternScale;
// A base colour texture (sRGB, sampled as linear) multiplying the albedo, for loaded
// models; glTF's texture coordinates start at the image's top, the texture's at its
// bottom (Texture::from_image), hence the flip.
uniform sampler2D BaseColorMap;
uniform int UseBaseColorMap;

in vec3 ObjectOffset;
in vec3 WorldNormal;
in vec2 Uv;

layout(location = 0) out vec4 AlbedoSpecular;
layout(location = 1) out vec4 NormalEmissive;

void main()
{
    float t = 0.0;
    if (Pattern == 1) {
        vec2 c = floor(ObjectOffset.xz * PatternScale);
        t = mod(c.x + c.y, 2.0);
    } else if (Pattern == 2) {
        t = step(0.5, fract(ObjectOffset.y * PatternScale));
    } else if (Pattern == 3) {
        vec2 c = floor(Uv * PatternScale);
        t = mod(c.x + c.y, 2.0);
    }
    vec3 albedo = mix(Albedo, Albedo2, t);
    if (UseBaseColorMap != 0) {
        albedo *= texture(BaseColorMap, vec2(Uv.x, 1.0 - Uv.y)).rgb;
    }
    AlbedoSpecular = vec4(albedo, Specular);
    NormalEmissive = vec4(normalize(WorldNormal), Emissive);
}
