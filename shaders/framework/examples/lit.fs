// 03_scene_graph: one colour per node (a geometry uniform), lit from one direction.
uniform vec3 Albedo;
uniform vec3 LightDirection;

in vec3 WorldNormal;
layout(location = 0) out vec4 Color;

void main()
{
    float lambert = max(dot(normalize(WorldNormal), LightDirection), 0.0);
    // Colours here are display values written as they are (lessons 01-03 skip the HDR
    // and tone mapping that 04 introduces).
    Color = vec4(Albedo * (0.15 + 0.85 * lambert), 1.0);
}
