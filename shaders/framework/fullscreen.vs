// A full-screen triangle from gl_VertexID (no vertex buffer): corners (-1,-1), (3,-1),
// (-1,3) cover the viewport; Uv is 0..1 across it. Layered: one per view, in its layer.
#include "common/views_vertex.glsl"

out vec2 Uv;

void main()
{
    vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    Uv = corner;
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
    select_view_layer();
}
