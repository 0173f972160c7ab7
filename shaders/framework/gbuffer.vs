// G-buffer pass for opaque geometry (one view, or layered: see common/views.glsl).
#include "common/views_vertex.glsl"

layout(location = 0) in vec3 Vertex;
layout(location = 1) in vec3 Normal;
layout(location = 2) in vec2 Texcoord;
layout(location = 3) in vec4 Tangent; // (0, 0, 0, 1) where the mesh stores none

uniform mat4 World;                  // automatic
uniform mat4 WorldInverseTranspose;  // automatic: the normal matrix
uniform mat4 WorldViewProjection PER_VIEW; // automatic

out vec3 WorldPosition;
out vec3 ObjectOffset; // the vertex relative to the node's origin, in world orientation and scale
out vec3 WorldNormal;
out vec4 WorldTangent;
out vec2 Uv;

void main()
{
    WorldPosition = (World * vec4(Vertex, 1.0)).xyz;
    ObjectOffset = mat3(World) * Vertex;
    WorldNormal = mat3(WorldInverseTranspose) * Normal;
    WorldTangent = vec4(mat3(World) * Tangent.xyz, Tangent.w);
    Uv = Texcoord;
    gl_Position = WorldViewProjection THIS_VIEW * vec4(Vertex, 1.0);
    select_view_layer();
}
