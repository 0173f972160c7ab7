// Point-light falloff; the CPU twin is framework::Light::attenuation.
// (1 - (d/r)^4)^2 / (1 + d^2): inverse-square-like near, exactly zero at the radius.
float light_attenuation(float d, float radius)
{
    float x = clamp(d / radius, 0.0, 1.0);
    float w = max(1.0 - x * x * x * x, 0.0);
    return w * w / (1.0 + d * d);
}
