// Output: exposure, ACES fit, sRGB encoding, into an 8-bit target or the window.
#include "common/tonemap.glsl"

uniform sampler2D Hdr;
uniform float Exposure;

in vec2 Uv;
layout(location = 0) out vec4 Color;

void main()
{
    vec3 hdr = texelFetch(Hdr, ivec2(gl_FragCoord.xy), 0).rgb;
    // A NaN or Inf from any earlier pass must not reach the image.
    hdr = clamp(hdr, vec3(0.0), vec3(65504.0));
    if (any(isnan(hdr))) hdr = vec3(0.0);
    Color = vec4(srgb_encode(tonemap_aces(hdr * Exposure)), 1.0);
}
