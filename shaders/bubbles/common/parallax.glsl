// Parallax correction of a reflection map captured somewhere else (Lagarde & Zanuttini
// 2012, "Local image-based lighting with parallax-corrected cubemaps"; not in the report).
//
// A bubble's map is captured at its centre; a face captured a few frames ago was
// captured where the bubble was then, and a map lent by a neighbour (while the bubble's
// own fills) at the neighbour's centre. Looking the map up along the reflected direction
// r then shows what r sees from that other centre. Instead: follow r from the bubble's
// centre now to a proxy of the environment — the courtyard's walled interior as a box,
// open to the sky above — and look up the direction from the capture's centre to that
// point. Where the face is fresh (its offset is 0) the lookup is r itself, bit for bit.

// ParallaxCorrection: common/bubble_variant.glsl.
uniform vec3 ParallaxBoxMin;  // world (relative to the eye, as everything)
uniform vec3 ParallaxBoxMax;
// Per face (GL order +x, -x, +y, -y, +z, -z): the bubble's centre now minus the centre
// that face was captured at (a map's faces may be captured in different frames).
uniform vec3 ProbeOffset[6];

// The face a direction falls on, as the cube map's own selection (largest component).
int cube_face(vec3 r)
{
    vec3 a = abs(r);
    if (a.x >= a.y && a.x >= a.z) return r.x >= 0.0 ? 0 : 1;
    if (a.y >= a.z) return r.y >= 0.0 ? 2 : 3;
    return r.z >= 0.0 ? 4 : 5;
}

vec3 parallax_corrected(vec3 r, vec3 centre)
{
    if (!ParallaxCorrection) {
        return r;
    }
    // The offset of the face the ray falls on uncorrected: near a face's edge the
    // corrected ray may land on the neighbour, captured elsewhere, a small error.
    vec3 offset = ProbeOffset[cube_face(r)];
    if (offset == vec3(0.0)) {
        return r;
    }
    // The far side of the box along r from the centre (the centre is inside it).
    vec3 safe = mix(r, vec3(1e-12), lessThan(abs(r), vec3(1e-12)));
    vec3 far_side = max((ParallaxBoxMax - centre) / safe, (ParallaxBoxMin - centre) / safe);
    float t = min(min(far_side.x, far_side.y), far_side.z);
    if (!(t > 0.0)) {
        return r; // the centre is outside the proxy: nothing to correct against
    }
    // From the capture's centre (centre - offset) to the proxy's point (centre + t·r).
    // Unit length: llvmpipe's cube-map level of detail is not invariant to the lookup
    // vector's scale, and an unnormalised one (length t, up to the box's size) picked
    // wrong mip levels — worse than no correction for a few frames' staleness.
    return normalize(t * r + offset);
}
