// Forward-shaded reference for the deferred pipeline test: the same lighting in one pass.
#include "../../shaders/gbuffer.vs"
