#pragma once
// A small synthetic scene for tests, benchmarks and examples: three bright tubes along z
// (lumen 400 HU in fat at -100 HU) with a narrowing each at mid-height that obstructs
// 50 %, 70 % and 90 % of the lumen diameter, and a stenosis map marking the narrowings
// with those degrees: a Gaussian along z times 1 - (d/r)^2 across the lumen of radius r,
// peaking on the centreline as Hessian-based measures do, so that the constriction lies
// inside the lumen's wall as in CCTA. Spacing is honoured: sizes are in mm.
#include "framework/volume/volume.h"

namespace stenomap::render {

struct TubeScene {
  Volume<float> intensity;  // HU
  Volume<float> map;        // [0,1]
};

// n^3 voxels of `spacing_mm`; the tubes' radius is n * spacing / 12.
TubeScene three_tube_scene(int n, double spacing_mm = 0.5);

}  // namespace stenomap::render
