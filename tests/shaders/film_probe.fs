// The physical mode's GLSL against its CPU twin, one sample per texel of Inputs
// (RGBA32F): Probe 0 looks up the reflectance table at (thickness, cos θ) = Inputs.xy;
// Probe 1 evaluates the film thickness at the unit point Inputs.xyz; Probe 2 shades
// a film over a background through the dual-source blend: Color = R * Environment,
// Transmittance = 1 - R, so the target ends as R * Environment + (1 - R) * background.
#include "../../shaders/bubbles/common/film_table.glsl"
#include "../../shaders/bubbles/common/film_thickness.glsl"
uniform sampler2D Inputs;
uniform int Probe;
uniform vec3 Environment;
layout(location = 0, index = 0) out vec4 Color;
layout(location = 0, index = 1) out vec4 Transmittance;
void main()
{
    vec4 x = texelFetch(Inputs, ivec2(gl_FragCoord.xy), 0);
    Transmittance = vec4(0.0);
    if (Probe == 0) {
        Color = vec4(film_reflectance(x.x, x.y), 1.0);
    } else if (Probe == 1) {
        Color = vec4(film_thickness(x.xyz), 0.0, 0.0, 1.0);
    } else {
        vec3 r = film_reflectance(x.x, x.y);
        Color = vec4(r * Environment, 1.0);
        Transmittance = vec4(1.0 - r, 1.0);
    }
}
