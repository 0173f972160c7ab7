// The physical mode's reflectance table (bubbles/src/physics/film_table.rs): texel
// (i, j) holds the white-balanced linear-sRGB reflectance R of a free soap film of
// thickness i / (FILM_TABLE_W - 1) * FILM_MAX_NM at incidence cosine j / (FILM_TABLE_H - 1)
// (the angle in air), integrated over the spectrum. The film absorbs nothing, so what
// it transmits is 1 - R. FILM_TABLE_W, FILM_TABLE_H and FILM_MAX_NM are defined by the
// loader from the Rust constants.
uniform sampler2D FilmTable;

vec3 film_reflectance(float thickness_nm, float cos_incidence)
{
    float x = clamp(thickness_nm / FILM_MAX_NM, 0.0, 1.0) * (FILM_TABLE_W - 1.0);
    float y = clamp(cos_incidence, 0.0, 1.0) * (FILM_TABLE_H - 1.0);
    vec2 uv = (vec2(x, y) + 0.5) / vec2(FILM_TABLE_W, FILM_TABLE_H);
    // Out-of-gamut colours can have a component a little below 0: clamp, so that the
    // transmission 1 - R stays within [0, 1] too.
    return clamp(textureLod(FilmTable, uv, 0.0).rgb, 0.0, 1.0);
}
