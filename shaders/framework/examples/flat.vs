// 01_triangle: positions straight to clip space, the colour carried in the Normal slot.
layout(location = 0) in vec3 Vertex;
layout(location = 1) in vec3 Normal;

out vec3 Colour;

void main()
{
    Colour = Normal;
    gl_Position = vec4(Vertex, 1.0);
}
