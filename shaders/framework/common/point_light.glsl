// Point-light falloff; the CPU twin is framework::Light::attenuation.
// (1 - (d/r)^4)^2 / (1 + d^2): inverse-square-like near, exactly zero at the radius.
// The same over a patch of radius `patch` around the lit point: 1 + d^2 + patch^2 in the
// denominator, which keeps the mean over the patch of a lamp close to it (its spot's
// peak) from being read as the peak (the lamp correction lights mip-averaged surfaces).
// With patch = 0 it is the point's, bit for bit.
float light_attenuation_over(float d, float radius, float patch)
{
    float x = clamp(d / radius, 0.0, 1.0);
    float w = max(1.0 - x * x * x * x, 0.0);
    return w * w / (1.0 + d * d + patch * patch);
}

float light_attenuation(float d, float radius)
{
    return light_attenuation_over(d, radius, 0.0);
}
