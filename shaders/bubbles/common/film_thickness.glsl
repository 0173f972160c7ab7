// The thickness of a draining soap film over the bubble (the physical mode).
//
// Gravity drains the film downwards, so it is thin at the top and thick at the bottom;
// the profile is exponential in height h = (y + 1) / 2 of the bubble-local unit point:
//   d0(h) = FilmBottomNm * (FilmTopNm / FilmBottomNm)^h.
// Marginal regeneration stirs it into swirling bands: the profile is modulated by
//   1 + FilmSwirl * s,  s = mix(snoise(Ry(a) q), snoise(Ry(b) q'), h),
// two noise fields turned about the vertical at different rates (a near the bottom,
// b near the top: a shear flow), cross-faded by height so that each stays continuous
// while its angle is reduced to [0, 2pi) on the CPU (in f64, like every time input),
// which hands on its cosine and sine (SwirlTurns).
// The whole film thins over the bubble's life by FilmThinning = 1 / sqrt(1 + t / drain_s)
// (the t^(-1/2) law of a draining vertical film), computed on the CPU.
// Below BLACK_FILM_NM a film turns abruptly into a "black" film a few nm thick (it
// reflects almost nothing); the step is smoothed over a few nm so it does not alias.
#include "simplex_noise.glsl"
#include "noise_offset.glsl"

uniform float FilmTopNm;
uniform float FilmBottomNm;
uniform float FilmSwirl;
uniform float FilmThinning;
uniform vec4 SwirlTurns; // cos a, sin a, cos b, sin b (bubbles/src/render/film.rs)

const float BLACK_FILM_NM = 30.0;
const float NEWTON_BLACK_NM = 6.0;
const float SWIRL_FREQUENCY = 1.7;

// q turned about the vertical by the angle whose cosine and sine are cs.
vec3 turned_about_y(vec3 q, vec2 cs)
{
    return vec3(cs.x * q.x + cs.y * q.z, q.y, -cs.y * q.x + cs.x * q.z);
}

float film_thickness(vec3 q)
{
    float h = clamp(q.y * 0.5 + 0.5, 0.0, 1.0);
    float top = max(FilmTopNm, 1.0), bottom = max(FilmBottomNm, 1.0);
    float d = bottom * pow(top / bottom, h);
    float low = snoise(turned_about_y(q, SwirlTurns.xy) * SWIRL_FREQUENCY + NoiseOffset);
    float high = snoise(turned_about_y(q, SwirlTurns.zw) * SWIRL_FREQUENCY + NoiseOffset.yzx);
    d *= max(1.0 + FilmSwirl * mix(low, high, h), 0.0);
    d *= FilmThinning;
    return mix(NEWTON_BLACK_NM, d, smoothstep(BLACK_FILM_NM - 4.0, BLACK_FILM_NM, d));
}
