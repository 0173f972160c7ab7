// The sky behind the forward reference.
#include "../../shaders/framework/common/sky.glsl"
uniform mat4 ViewProjectionInverse;
uniform vec3 ViewPosition;
in vec2 Uv;
layout(location = 0) out vec4 Color;
void main()
{
    vec4 far = ViewProjectionInverse * vec4(Uv * 2.0 - 1.0, 0.0, 1.0); // reversed-Z: 0 is far
    Color = vec4(sky_radiance(normalize(far.xyz / far.w - ViewPosition)), 1.0);
}
