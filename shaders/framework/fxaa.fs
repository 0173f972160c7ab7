// Post-process anti-aliasing of the tone-mapped image, after the algorithm Timothy
// Lottes published as FXAA (NVIDIA, 2009; its "quality" variant, 3.11), written here
// from that description. It runs after deferred shading and needs no extra samples:
//
// 1. Luma contrast: a pixel whose 4-neighbourhood spans less than EDGE_THRESHOLD of its
//    brightest luma (or EDGE_THRESHOLD_MIN in the dark) is not on an edge: kept. It is
//    discarded: the pass copied the image into its target first (framework
//    render/antialias.rs), and on llvmpipe only a discard stops the rest of the shader.
// 2. Orientation: second differences down the three columns against along the three
//    rows of the 3x3 neighbourhood say whether the edge runs horizontally or vertically.
// 3. Side: of the two neighbours across the edge, the one with the larger luma step is
//    the other side; the search runs along the line half a texel toward it.
// 4. Extent: step along the edge both ways (in growing steps) until the luma there
//    leaves the edge's average by a quarter of the step across it: the edge's ends.
// 5. Blend: the nearer end decides how far across the edge this pixel lies; the pixel is
//    resampled (bilinearly) that far toward the other side — a coverage estimate. A
//    sub-pixel term (how much the pixel stands out from its neighbourhood's low-pass)
//    sets a floor, which softens isolated one-pixel features.
//
// Works on the sRGB-encoded output (luma of encoded values, as the method intends).

uniform sampler2D Ldr; // linear filtering, clamped

in vec2 Uv;
layout(location = 0) out vec4 Color;

const float EDGE_THRESHOLD = 0.125;
const float EDGE_THRESHOLD_MIN = 0.0312;
const float SUBPIXEL_QUALITY = 0.75;
// The search along the edge: a first step of one texel each way, then growing ones
// (the whitepaper's medium preset: 5 steps, reaching 20.5 texels each way). More
// steps find the ends of longer, shallower edges; on llvmpipe each costs two fetches
// for the whole SIMD group, so the count is what the frame pays for.
const int SEARCH_STEPS = 5;

float step_size(int i)
{
    return i == 1 ? 1.5 : i == 2 ? 2.0 : i == 3 ? 4.0 : 12.0;
}

float luma(vec3 c)
{
    return dot(c, vec3(0.299, 0.587, 0.114));
}

float luma_at(vec2 uv)
{
    return luma(textureLod(Ldr, uv, 0.0).rgb);
}

// A pixel's own texel: what the filtered lookup at its centre returns, without the
// filtering (on llvmpipe the nine taps of the neighbourhood are a large part of the pass).
float luma_of(ivec2 p)
{
    return luma(texelFetch(Ldr, p, 0).rgb);
}

void main()
{
    ivec2 size = textureSize(Ldr, 0);
    vec2 texel = 1.0 / vec2(size);
    vec2 uv = gl_FragCoord.xy * texel; // this pixel's centre
    ivec2 p = ivec2(gl_FragCoord.xy);
    ivec2 last = size - 1;
    // The neighbours, clamped at the border as the clamped sampler was.
    ivec2 up = ivec2(0, 1);
    ivec2 right = ivec2(1, 0);
    vec3 centre = texelFetch(Ldr, p, 0).rgb;
    float m = luma(centre);
    float n = luma_of(min(p + up, last));
    float s = luma_of(max(p - up, ivec2(0)));
    float e = luma_of(min(p + right, last));
    float w = luma_of(max(p - right, ivec2(0)));
    float lo = min(m, min(min(n, s), min(e, w)));
    float hi = max(m, max(max(n, s), max(e, w)));
    float range = hi - lo;
    if (range < max(EDGE_THRESHOLD_MIN, hi * EDGE_THRESHOLD)) {
        discard;
    }
    float ne = luma_of(clamp(p + up + right, ivec2(0), last));
    float sw = luma_of(clamp(p - up - right, ivec2(0), last));
    float nw = luma_of(clamp(p + up - right, ivec2(0), last));
    float se = luma_of(clamp(p - up + right, ivec2(0), last));

    // 5b. The sub-pixel floor.
    float low_pass = (2.0 * (n + s + e + w) + (ne + nw + se + sw)) / 12.0;
    float stands_out = smoothstep(0.0, 1.0, clamp(abs(low_pass - m) / range, 0.0, 1.0));
    float subpixel = stands_out * stands_out * SUBPIXEL_QUALITY;

    // 2. Orientation.
    float across_rows = abs(nw - 2.0 * w + sw) + 2.0 * abs(n - 2.0 * m + s) + abs(ne - 2.0 * e + se);
    float across_columns = abs(nw - 2.0 * n + ne) + 2.0 * abs(w - 2.0 * m + e) + abs(sw - 2.0 * s + se);
    bool horizontal = across_rows >= across_columns;

    // 3. Side: one texel across the edge, toward the steeper neighbour.
    float before = horizontal ? s : w;
    float after = horizontal ? n : e;
    float step_before = abs(before - m);
    float step_after = abs(after - m);
    float across = horizontal ? texel.y : texel.x;
    float edge_luma;
    if (step_before >= step_after) {
        across = -across;
        edge_luma = 0.5 * (before + m);
    } else {
        edge_luma = 0.5 * (after + m);
    }
    float threshold = 0.25 * max(step_before, step_after);
    vec2 on_edge = uv + (horizontal ? vec2(0.0, 0.5 * across) : vec2(0.5 * across, 0.0));
    vec2 along = horizontal ? vec2(texel.x, 0.0) : vec2(0.0, texel.y);

    // 4. Extent: walk both ways until the luma leaves the edge's.
    vec2 uv1 = on_edge - along;
    vec2 uv2 = on_edge + along;
    float end1 = luma_at(uv1) - edge_luma;
    float end2 = luma_at(uv2) - edge_luma;
    bool done1 = abs(end1) >= threshold;
    bool done2 = abs(end2) >= threshold;
    for (int i = 1; i < SEARCH_STEPS && !(done1 && done2); ++i) {
        if (!done1) {
            uv1 -= along * step_size(i);
            end1 = luma_at(uv1) - edge_luma;
            done1 = abs(end1) >= threshold;
        }
        if (!done2) {
            uv2 += along * step_size(i);
            end2 = luma_at(uv2) - edge_luma;
            done2 = abs(end2) >= threshold;
        }
    }
    float dist1 = horizontal ? uv.x - uv1.x : uv.y - uv1.y;
    float dist2 = horizontal ? uv2.x - uv.x : uv2.y - uv.y;
    bool nearer_is_1 = dist1 < dist2;
    float nearest = min(dist1, dist2);
    float length_along = dist1 + dist2;

    // 5. Coverage: only if the nearer end turns the way this pixel does (else this pixel
    // is on the far side of the edge's staircase and stays).
    float end = nearer_is_1 ? end1 : end2;
    bool centre_darker = m < edge_luma;
    float offset = ((end < 0.0) != centre_darker) ? 0.5 - nearest / length_along : 0.0;
    offset = max(offset, subpixel);
    vec2 sample_at = uv + (horizontal ? vec2(0.0, offset * across) : vec2(offset * across, 0.0));
    Color = vec4(textureLod(Ldr, sample_at, 0.0).rgb, 1.0);
}
