#pragma once
// The reading view of the selected lesion, in the bottom pane when there is no feature
// table: its branch as a straightened CPR laid left to right (arc along x), the lesion's
// extent marked and labelled with its degree, and beside it the cross-section at the
// lesion's centre (framework/render/cpr.h).
#include "framework/render/image.h"
#include "viewer/viewer_session.h"

namespace stenomap::viewer {

// An image of `width` x `height` pixels; a note in it when the branch's centreline is
// not in the files beside lesions.json.
render::Image render_lesion_reading(const ViewerSession& s, size_t lesion, int width, int height);

}  // namespace stenomap::viewer
