// The sky: the procedural one (ground below the horizon, a horizon-to-zenith gradient
// above, and a sun with a soft halo) or, with SkyFromMap, an environment cube map made
// from an HDR panorama (framework/src/render/environment.rs). Also the colour of the
// ambient light: for the map, one of its small mips (a crude image-based diffuse term:
// the average radiance of the hemisphere's neighbourhood around n).
// A constant in the composite's variants (SKY_FROM_MAP: DeferredRenderer, which
// specialises the program for the sky it has), so a procedural sky pays for no lookup.
#ifdef SKY_FROM_MAP
const int SkyFromMap = SKY_FROM_MAP;
#else
uniform int SkyFromMap;
#endif
uniform samplerCube SkyMap;
uniform float SkyAmbientLod;
uniform vec3 SkyZenith;
uniform vec3 SkyHorizon;
uniform vec3 SkyGround;
uniform vec3 SunDirection;
uniform vec3 SunColor;

vec3 sky_radiance(vec3 dir)
{
    if (SkyFromMap != 0) {
        return textureLod(SkyMap, dir, 0.0).rgb;
    }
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
    if (SkyFromMap != 0) {
        return textureLod(SkyMap, n, SkyAmbientLod).rgb;
    }
    return mix(SkyGround, mix(SkyHorizon, SkyZenith, 0.5), n.y * 0.5 + 0.5);
}
