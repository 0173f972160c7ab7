// Procedural patterns averaged over the pixel's footprint (box-filtered), so that a
// pattern finer than a pixel or a cube-map texel shows its mean colour instead of
// aliasing. A texture gets this from its mip chain; a pattern computed per pixel has no
// mips, and a point-sampled checker seen at a grazing angle in a 32² cube face is
// mostly noise: the reference (512² faces box-filtered down their mip chains) averages
// it, a small face did not (docs/notebook.md, *The faces' own aliasing*).
//
// The footprint is fwidth of the pattern's coordinate: call these in uniform control
// flow (the derivatives are taken here).

// The integral from 0 to x of the square wave that is 0 on [0, 1) and 1 on [1, 2),
// repeating every 2: one unit for each whole period, plus the part of the current
// period past 1.
float square_wave_integral(float x)
{
    float periods = floor(0.5 * x);
    return periods + max(x - 2.0 * periods - 1.0, 0.0);
}

// The mean of that wave over [x - w/2, x + w/2]. A width below 1e-5 (a flat
// derivative, or magnification far past a pixel per period) is the point sample's
// limit; the clamp only keeps the division finite.
float filtered_square_wave(float x, float w)
{
    // The wave repeats every 2, so its mean does too: start within the first period, or
    // far from 0 the two integrals below are large and their difference is rounding.
    x -= 2.0 * floor(0.5 * x);
    w = max(w, 1e-5);
    return (square_wave_integral(x + 0.5 * w) - square_wave_integral(x - 0.5 * w)) / w;
}

// A checker of unit cells over p (1 where exactly one of floor(p.x), floor(p.y) is odd),
// averaged over the pixel. The checker is the exclusive or of two square waves; over a
// footprint that is a product of intervals in x and y the two are independent, so the
// mean of a xor b is a + b − 2ab exactly.
float filtered_checker(vec2 p)
{
    vec2 w = fwidth(p);
    float a = filtered_square_wave(p.x, w.x);
    float b = filtered_square_wave(p.y, w.y);
    return a + b - 2.0 * a * b;
}

// Horizontal bands one unit high (0 on [0, 0.5), 1 on [0.5, 1) of each unit), averaged
// over the pixel: the square wave at twice the coordinate.
float filtered_bands(float y)
{
    float x = 2.0 * y;
    return filtered_square_wave(x, fwidth(x));
}
