// A bubble's own place in the noise field: a bounded per-bubble offset added to every
// noise input (wobble, colour, film swirls), so bubbles differ and the inputs stay
// small wherever the bubble is (set by the app from the bubble's seed and time).
uniform vec3 NoiseOffset;
