// A bubble: a unit sphere (scaled by the node to its radius) whose vertices wobble along
// the normal (common/wobble.glsl, report section 2.2).
#include "common/wobble.glsl"
#include "common/views_vertex.glsl"

layout(location = 0) in vec3 Vertex;

uniform mat4 World;                 // automatic
uniform mat4 WorldInverseTranspose; // automatic
uniform mat4 WorldViewProjection PER_VIEW; // automatic (per view when layered)
uniform bool PixelNormals;          // the fragment stage computes the normal: skip it here

out vec3 WorldPosition;
out vec3 WorldNormal;
out vec3 LocalPosition;

void main()
{
    vec3 q = normalize(Vertex);
    vec3 p = wobbled(q);
    LocalPosition = q;
    WorldPosition = (World * vec4(p, 1.0)).xyz;
    WorldNormal = PixelNormals ? vec3(0.0) : mat3(WorldInverseTranspose) * wobbled_normal(q);
    gl_Position = WorldViewProjection THIS_VIEW * vec4(p, 1.0);
    select_view_layer();
}
