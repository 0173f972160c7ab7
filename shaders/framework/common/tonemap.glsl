// Tone mapping and output encoding.

// Narkowicz's 2015 fit of the ACES filmic curve (input pre-scaled by 0.6).
vec3 tonemap_aces(vec3 x)
{
    x *= 0.6;
    return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

// The sRGB transfer function (IEC 61966-2-1), linear 0..1 to encoded 0..1.
vec3 srgb_encode(vec3 c)
{
    c = clamp(c, 0.0, 1.0);
    vec3 lo = c * 12.92;
    vec3 hi = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
    return mix(lo, hi, step(vec3(0.0031308), c));
}
