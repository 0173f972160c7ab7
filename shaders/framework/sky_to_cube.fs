// One face of a cube map of the procedural sky (common/sky.glsl): what image-based
// lighting prefilters when a scene with metallic-roughness surfaces has no panorama
// (framework/src/render/image_lighting/mod.rs).
#define SKY_FROM_MAP 0
#include "common/sky.glsl"

uniform vec3 FaceForward;
uniform vec3 FaceUp;
uniform float FaceSize;

in vec2 Uv;
layout(location = 0) out vec4 Color;

void main()
{
    vec3 right = normalize(cross(FaceForward, FaceUp));
    vec3 up = cross(right, FaceForward);
    vec2 p = gl_FragCoord.xy / FaceSize * 2.0 - 1.0;
    Color = vec4(sky_radiance(normalize(FaceForward + p.x * right + p.y * up)), 1.0);
}
