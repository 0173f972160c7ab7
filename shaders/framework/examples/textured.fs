// 02_textured_mesh, 05_render_to_texture: the texture, lit by one fixed direction so the
// faces of a box read apart (half ambient, half Lambert).
uniform sampler2D Image;
uniform vec3 LightDirection; // towards the light, unit length

in vec3 WorldNormal;
in vec2 Uv;
layout(location = 0) out vec4 Color;

void main()
{
    float lambert = max(dot(normalize(WorldNormal), LightDirection), 0.0);
    vec3 albedo = texture(Image, Uv).rgb;
    Color = vec4(albedo * (0.5 + 0.5 * lambert), 1.0);
}
