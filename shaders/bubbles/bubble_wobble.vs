// The wobble once per bubble per frame (`[reflections] wobble_once`): the bubble's mesh,
// a unit sphere, wobbled by common/wobble.glsl exactly as bubble.vs does per draw, with
// each vertex's position and normal written into a buffer by transform feedback
// (Renderer::transform_vertices). bubble.vs then draws that buffer (PreWobbled) in the
// main view and in every cube face the bubble appears in, without computing the noise
// again: the report's way evaluated snoise three times per vertex per draw, and a bubble
// is drawn into up to 6 × (N − 1) faces of the others.
#include "common/wobble.glsl"

layout(location = 0) in vec3 Vertex;

out vec3 WobbledVertex; // bubble space, in radii
out vec3 WobbledNormal; // bubble space

void main()
{
    vec3 q = normalize(Vertex);
    WobbledVertex = wobbled_with_normal(q, WobbledNormal);
    // Nothing is rasterised (GL_RASTERIZER_DISCARD).
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}
