// Evaluates snoise at the point stored in each texel of Points (RGB32F) into R32F.
#include "../../shaders/bubbles/common/simplex_noise.glsl"
uniform sampler2D Points;
in vec2 Uv;
layout(location = 0) out vec4 Value;
void main()
{
    vec3 v = texelFetch(Points, ivec2(gl_FragCoord.xy), 0).xyz;
    Value = vec4(snoise(v), 0.0, 0.0, 1.0);
}
