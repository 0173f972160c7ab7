// Looking up the thin-film gradient (assets/thin_film_gradient.png, made by
// `bubbles gradient`): texel i holds the reflected colour of a film of thickness
// i / (FILM_TEXELS - 1) * FILM_MAX_NM at normal incidence, exposure-normalised.
// FILM_MAX_NM and FILM_TEXELS are defined by the loader from bubbles/src/gradient.rs.
uniform sampler2D Gradient;

vec3 film_colour(float thickness_nm)
{
    float texel = clamp(thickness_nm / FILM_MAX_NM, 0.0, 1.0) * (FILM_TEXELS - 1.0);
    return textureLod(Gradient, vec2((texel + 0.5) / FILM_TEXELS, 0.5), 0.0).rgb;
}
