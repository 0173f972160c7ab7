// 01_triangle: the interpolated vertex colour.
in vec3 Colour;
layout(location = 0) out vec4 Color;

void main()
{
    Color = vec4(Colour, 1.0);
}
