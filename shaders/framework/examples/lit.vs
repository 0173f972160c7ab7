// 03_scene_graph: a node placed by its world matrix (the product of its ancestors').
layout(location = 0) in vec3 Vertex;
layout(location = 1) in vec3 Normal;

uniform mat4 WorldViewProjection;     // automatic
uniform mat4 WorldInverseTranspose;   // automatic

out vec3 WorldNormal;

void main()
{
    WorldNormal = mat3(WorldInverseTranspose) * Normal;
    gl_Position = WorldViewProjection * vec4(Vertex, 1.0);
}
