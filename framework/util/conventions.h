#pragma once
// Conventions shared by methods, scoring and rendering that must agree without the
// judging code (eval/) knowing the method (methods/). See docs/method-notes.md.
namespace stenomap {

// T_constrict of eq. 3.12: the stenosis-map value above which a voxel is shown in the
// constriction colour, and the default detection threshold of the region scorer.
// Chosen by measurement on the phantom suites (docs/method-notes.md).
inline constexpr double kDefaultTConstrict = 0.3;

}  // namespace stenomap
