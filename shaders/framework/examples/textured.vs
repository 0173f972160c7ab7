// 02_textured_mesh, 05_render_to_texture: a mesh with texture coordinates, placed by the
// automatic WorldViewProjection uniform.
layout(location = 0) in vec3 Vertex;
layout(location = 1) in vec3 Normal;
layout(location = 2) in vec2 Texcoord;

uniform mat4 WorldViewProjection;     // automatic
uniform mat4 WorldInverseTranspose;   // automatic: the normal matrix

out vec3 WorldNormal;
out vec2 Uv;

void main()
{
    WorldNormal = mat3(WorldInverseTranspose) * Normal;
    Uv = Texcoord;
    gl_Position = WorldViewProjection * vec4(Vertex, 1.0);
}
