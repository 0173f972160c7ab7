// A bubble's surface (report section 2): translucency, the radial and noise colour
// components, and the reflection from its own dynamic cube map, outside and inside.
//
// Translucency (2.1):  alpha = c - f(N.V),  f(x) = (c - AlphaCentre) * x^AlphaPower,
//   c = AlphaRim: a clear middle (alpha = AlphaCentre where the surface faces the eye)
//   and a more opaque, coloured rim (alpha -> c at grazing angles).
// Radial colour (2.2): the same f, normalised to [0, 1] ("facing"), picks a film
//   thickness between RadialThickness.x (rim) and RadialThickness.y (facing), looked up
//   in the thin-film gradient.
// Noise colour (2.2): snoise of the bubble-local point picks a thickness between
//   NoiseThickness.x (noise -1) and NoiseThickness.y (noise +1).
// Reflection (2.3): the bubble's cube map along reflect(-V, N); on the inner surface N
//   is flipped to face the eye, so the inside reflects too.
// Final (fig. 6): film = mix(radial, noise, NoiseWeight);
//   rgb = ReflectionWeight * env * mix(1, film, FilmTint) + FilmWeight * film.
#include "common/simplex_noise.glsl"
#include "common/thin_film.glsl"
#include "common/views_fragment.glsl"

#define MODE_RADIAL 0
#define MODE_NOISE 1
#define MODE_CUBEMAP 2
#define MODE_FINAL 3
#define MODE_UNDERWATER 4

uniform samplerCube Reflection;
uniform int Mode;
uniform vec3 ViewPosition PER_VIEW; // automatic
uniform float AlphaRim;
uniform float AlphaCentre;
uniform float AlphaPower;
uniform vec2 RadialThickness;
uniform vec2 NoiseThickness;
uniform float ColourNoiseFrequency;
uniform vec3 NoiseOffset;
uniform float NoiseWeight;
uniform float ReflectionWeight;
uniform float FilmWeight;
uniform float FilmTint;

in vec3 WorldPosition;
in vec3 WorldNormal;
in vec3 LocalPosition;
layout(location = 0) out vec4 Color;

void main()
{
    vec3 n = normalize(WorldNormal);
    n = gl_FrontFacing ? n : -n;
    vec3 to_eye = ViewPosition THIS_VIEW - WorldPosition;
    vec3 v = to_eye / max(length(to_eye), 1e-20);
    float ndv = clamp(dot(n, v), 0.0, 1.0);

    float facing = pow(ndv, AlphaPower);
    float alpha = AlphaRim - (AlphaRim - AlphaCentre) * facing;

    vec3 radial = film_colour(mix(RadialThickness.x, RadialThickness.y, facing));
    float noise = snoise(LocalPosition * ColourNoiseFrequency + NoiseOffset.zxy);
    vec3 noisy = film_colour(mix(NoiseThickness.x, NoiseThickness.y, noise * 0.5 + 0.5));
    // Mipmapped: a small bubble samples a filtered map instead of aliasing.
    vec3 env = texture(Reflection, reflect(-v, n)).rgb;

    vec3 rgb;
    if (Mode == MODE_RADIAL) {
        rgb = radial;
    } else if (Mode == MODE_NOISE) {
        rgb = noisy;
    } else if (Mode == MODE_CUBEMAP) {
        rgb = env;
        alpha = 1.0;
    } else if (Mode == MODE_UNDERWATER) {
        rgb = env;
    } else {
        vec3 film = mix(radial, noisy, NoiseWeight);
        rgb = ReflectionWeight * env * mix(vec3(1.0), film, FilmTint) + FilmWeight * film;
    }
    Color = vec4(rgb, alpha);
}
