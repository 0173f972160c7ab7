// A pixel rectangle of the target as two triangles from gl_VertexID (6 vertices): the
// deferred composite's tiles, each drawn with the lights that reach it. Its edges lie on
// pixel edges, so it covers exactly the pixels of the rectangle — what a scissor would
// keep, and unlike a scissor it can differ per view in a layered draw.
#include "common/views_vertex.glsl"
#include "common/depth.glsl"

uniform vec4 ScreenRect PER_VIEW; // x, y, width, height in pixels
uniform vec2 InvResolution;

void main()
{
    const vec2 CORNERS[6] = vec2[6](vec2(0, 0), vec2(1, 0), vec2(1, 1),
                                    vec2(0, 0), vec2(1, 1), vec2(0, 1));
    vec4 rect = ScreenRect THIS_VIEW;
    vec2 pixel = rect.xy + CORNERS[gl_VertexID] * rect.zw;
    // At the clear depth, so a depth test can pick the background or what was drawn.
    gl_Position = vec4(pixel * InvResolution * 2.0 - 1.0, NDC_CLEAR_DEPTH, 1.0);
    select_view_layer();
}
