// A bubble: a unit sphere (scaled by the node to its radius) whose vertices wobble along
// the normal (common/wobble.glsl, report section 2.2). With ExactSurface the fragment
// stage finds the surface itself (common/surface_hit.glsl), and what is drawn only
// decides which pixels look for it: in the main view the polygon around the bubble's
// silhouette (Silhouette; its corners placed by the CPU:
// bubbles/src/render/silhouette.rs), elsewhere the mesh as a shell around the surface
// (radius ShellRadius, no wobble). With PreWobbled (a bubble drawn
// into a cube face, FACE_MESH) the mesh was wobbled once this frame (bubble_wobble.vs):
// Vertex and Normal are the wobbled ones, and the draw, of the near wall alone, also
// carries the far wall behind each vertex (FarLocalPosition: bubble.fs shades both walls
// in one draw).
#include "common/wobble.glsl"
#include "common/bubble_variant.glsl"
#include "common/film_thickness.glsl"
#include "../framework/common/views_vertex.glsl"

layout(location = 0) in vec3 Vertex;
layout(location = 1) in vec3 Normal; // with PreWobbled: the wobbled normal

uniform mat4 World;                 // automatic
uniform mat4 WorldInverseTranspose; // automatic
uniform mat4 WorldViewProjection PER_VIEW; // automatic (per view when layered)
// ExactSurface: the fragment stage finds the surface and its normal, draw the shell;
// PreWobbled: the mesh is already wobbled (common/bubble_variant.glsl).
uniform float ShellRadius;          // in radii: just outside the wobble's reach (CPU, per mesh)
#ifndef FACE_MESH
// Per draw: 1 when the draw is the silhouette's polygon, whose vertex k goes to corner k
// (bubble-local); 0 for a shell (the program's default).
uniform int Silhouette;
uniform vec3 SilhouetteCorner[6];
#endif

out vec3 WorldPosition;
out vec3 WorldNormal;
out vec3 LocalPosition;
#ifdef FACE_MESH
// The physical film's thickness at the vertex: in a cube face the film is interpolated
// across the mesh, whose triangles are a few texels (bubble.fs, physical()).
out float FaceFilmNm;
// The far wall behind this vertex: the direction where the ray from the face's eye
// through the vertex leaves the sphere of the vertex's radius, then that of the wobbled
// radius there; its wobbled point (in the world), its wobbled normal (bubble-local) and
// the film's thickness there, each interpolated across the near wall's triangle as the
// near wall's own are.
uniform mat4 WorldInverse;          // automatic
uniform vec3 ViewPosition PER_VIEW; // automatic
out vec3 FarWorldPosition;
out vec3 FarNormal;
out vec3 FarLocalPosition;
out float FarFilmNm;

// The direction from the centre of where the ray from `eye` along the unit `d` leaves
// the sphere of `radius` (bubble-local).
vec3 ray_exit(vec3 eye, vec3 d, float radius)
{
    float b = dot(eye, d);
    float c = dot(eye, eye) - radius * radius;
    return normalize(eye + (sqrt(max(b * b - c, 0.0)) - b) * d);
}
#endif

void main()
{
    vec3 q = normalize(Vertex); // the wobble is radial: a wobbled vertex keeps its direction
    vec3 p;
    vec3 n = vec3(0.0);
    // Branches, not selects: the noise must not be evaluated where it is not used.
    if (ExactSurface) {
#ifdef FACE_MESH
        p = q * ShellRadius;
#else
        p = Silhouette != 0 ? SilhouetteCorner[gl_VertexID % 6] : q * ShellRadius;
#endif
    } else if (PreWobbled) {
        p = Vertex;
        n = Normal;
    } else {
        p = wobbled_with_normal(q, n);
    }
    LocalPosition = q;
#ifdef FACE_MESH
    FaceFilmNm = Mode == MODE_PHYSICAL ? film_thickness(q) : 0.0;
    vec3 eye = (WorldInverse * vec4(ViewPosition THIS_VIEW, 1.0)).xyz;
    vec3 d = normalize(p - eye);
    vec3 far = ray_exit(eye, d, length(p));
    far = ray_exit(eye, d, 1.0 + wobble(far));
    FarLocalPosition = far;
    vec3 far_normal;
    FarWorldPosition = (World * vec4(wobbled_with_normal(far, far_normal), 1.0)).xyz;
    FarNormal = far_normal;
    FarFilmNm = Mode == MODE_PHYSICAL ? film_thickness(far) : 0.0;
#endif
    WorldPosition = (World * vec4(p, 1.0)).xyz;
    WorldNormal = ExactSurface ? vec3(0.0) : mat3(WorldInverseTranspose) * n;
    gl_Position = WorldViewProjection THIS_VIEW * vec4(p, 1.0);
    select_view_layer();
}
