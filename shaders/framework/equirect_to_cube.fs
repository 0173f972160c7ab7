// One face of an environment cube map, resampled from an equirectangular panorama
// (framework/src/render/environment.rs). The face's camera basis is the one cube-map
// captures use (CubeFace::direction and up), so the map samples like a captured one.
//
// Panorama convention (documented in environment.rs): row 0 is straight up, the middle
// column looks along -Z, u grows toward +X; Rotation turns the panorama about +Y.
uniform sampler2D Panorama;   // linear, repeat (the seam at u = 0 wraps)
uniform vec3 FaceForward;
uniform vec3 FaceUp;
uniform float FaceSize;
uniform mat3 Rotation;
uniform float Scale;          // intensity * 2^exposure

in vec2 Uv;
layout(location = 0) out vec4 Color;

const float PI = 3.14159265358979;
const float HALF_MAX = 65504.0; // the largest half float: no Inf in an RGBA16F map

void main()
{
    vec3 right = normalize(cross(FaceForward, FaceUp));
    vec3 up = cross(right, FaceForward);
    vec2 p = gl_FragCoord.xy / FaceSize * 2.0 - 1.0;
    vec3 dir = Rotation * normalize(FaceForward + p.x * right + p.y * up);
    float u = 0.5 + atan(dir.x, -dir.z) / (2.0 * PI);
    float v = acos(clamp(dir.y, -1.0, 1.0)) / PI;
    // Keep the poles off the wrap: half a texel from the first and last rows.
    float half_texel = 0.5 / float(textureSize(Panorama, 0).y);
    v = clamp(v, half_texel, 1.0 - half_texel);
    vec3 c = textureLod(Panorama, vec2(u, v), 0.0).rgb * Scale;
    Color = vec4(min(c, vec3(HALF_MAX)), 1.0);
}
