// Evaluates snoise at the point stored in each texel of Points (RGB32F): the value of
// snoise in R, snoise_gradient's gradient in GBA.
#include "../../shaders/bubbles/common/simplex_noise.glsl"
uniform sampler2D Points;
in vec2 Uv;
layout(location = 0) out vec4 Value;
void main()
{
    vec3 v = texelFetch(Points, ivec2(gl_FragCoord.xy), 0).xyz;
    vec3 gradient;
    snoise_gradient(v, gradient);
    Value = vec4(snoise(v), gradient);
}
