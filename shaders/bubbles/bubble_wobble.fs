// Never runs: bubble_wobble.vs is drawn with GL_RASTERIZER_DISCARD for its transform
// feedback alone. A program still needs a fragment stage to link in the core profile.
out vec4 Colour;

void main()
{
    Colour = vec4(0.0);
}
