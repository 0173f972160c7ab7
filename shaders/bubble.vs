// A bubble: a unit sphere (scaled by the node to its radius) whose vertices wobble along
// the normal (common/wobble.glsl, report section 2.2). With ExactSurface the mesh is
// only a shell around the surface (radius ShellRadius, no wobble): the fragment stage
// finds the surface itself (common/surface_hit.glsl).
#include "common/wobble.glsl"
#include "common/views_vertex.glsl"

layout(location = 0) in vec3 Vertex;

uniform mat4 World;                 // automatic
uniform mat4 WorldInverseTranspose; // automatic
uniform mat4 WorldViewProjection PER_VIEW; // automatic (per view when layered)
uniform bool PixelNormals;          // the fragment stage computes the normal: skip it here
uniform bool ExactSurface;          // the fragment stage finds the surface: draw the shell
uniform float ShellRadius;          // in radii: just outside the wobble's reach (CPU, per mesh)

out vec3 WorldPosition;
out vec3 WorldNormal;
out vec3 LocalPosition;

void main()
{
    vec3 q = normalize(Vertex);
    vec3 p = ExactSurface ? q * ShellRadius : wobbled(q);
    LocalPosition = q;
    WorldPosition = (World * vec4(p, 1.0)).xyz;
    WorldNormal = PixelNormals || ExactSurface ? vec3(0.0) : mat3(WorldInverseTranspose) * wobbled_normal(q);
    gl_Position = WorldViewProjection THIS_VIEW * vec4(p, 1.0);
    select_view_layer();
}
