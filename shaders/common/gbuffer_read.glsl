// Reading the G-buffer in a full-screen pass.
uniform sampler2D AlbedoSpecular;   // rgb albedo, a specular strength
uniform sampler2D NormalEmissive;   // xyz world normal, w emissive scale
uniform sampler2D Depth;            // window-space depth 0..1
uniform vec2 InvResolution;         // 1 / target size in pixels
uniform mat4 ViewProjectionInverse; // automatic: clip -> world

// The world position of the pixel at window coordinates `frag` with depth `depth`.
vec3 world_position(vec2 frag, float depth)
{
    vec4 ndc = vec4(frag * InvResolution * 2.0 - 1.0, depth * 2.0 - 1.0, 1.0);
    vec4 world = ViewProjectionInverse * ndc;
    return world.xyz / world.w;
}
