// The vertex-stage half of views.glsl: call select_view_layer() in main().
#include "views.glsl"

#ifdef LAYERED
uniform int Layers[MAX_VIEWS]; // automatic: the target layer of each view
flat out int ViewIndex;        // the view this instance is seen by
flat out int ViewLayer;        // the layer it is written to
#define THIS_VIEW [gl_InstanceID]

void select_view_layer()
{
    ViewIndex = gl_InstanceID;
    ViewLayer = Layers[gl_InstanceID];
    gl_Layer = ViewLayer;
}
#else
#define THIS_VIEW

void select_view_layer()
{
}
#endif
