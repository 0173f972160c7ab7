// The procedural sky: ground below the horizon, a horizon-to-zenith gradient above, and
// a sun with a soft halo. Also the colour of the ambient light.
uniform vec3 SkyZenith;
uniform vec3 SkyHorizon;
uniform vec3 SkyGround;
uniform vec3 SunDirection;
uniform vec3 SunColor;

vec3 sky_radiance(vec3 dir)
{
    float y = dir.y;
    vec3 sky = y >= 0.0
        ? mix(SkyHorizon, SkyZenith, sqrt(clamp(y, 0.0, 1.0)))
        : mix(SkyHorizon, SkyGround, clamp(-y * 6.0, 0.0, 1.0));
    float c = max(dot(dir, SunDirection), 0.0);
    // Disc of about 1.5 degrees, plus a halo.
    sky += SunColor * (smoothstep(0.99965, 0.9998, c) + 0.004 * pow(c, 64.0));
    return sky;
}

// Ambient light arriving at a surface with normal n: the sky above, the ground below.
vec3 sky_ambient(vec3 n)
{
    return mix(SkyGround, mix(SkyHorizon, SkyZenith, 0.5), n.y * 0.5 + 0.5);
}
