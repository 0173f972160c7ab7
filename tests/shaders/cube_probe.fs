// Samples a cube map along Directions[i] into pixel (i, 0): GL's own face selection and
// texel orientation, end to end.
uniform samplerCube Cube;
uniform vec3 Directions[32];
in vec2 Uv;
layout(location = 0) out vec4 Color;
void main()
{
    int i = int(gl_FragCoord.x);
    Color = textureLod(Cube, Directions[i], 0.0);
}
