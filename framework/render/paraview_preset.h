#pragma once
// 1-D transfer functions as ParaView JSON colormap presets: a JSON array of objects with
// "Name", "ColorSpace", "RGBPoints" [x, r, g, b, ...] and "Points" [x, alpha, 0.5, 0, ...]
// (midpoint and sharpness; only the linear 0.5, 0 is supported). x is in the data's
// units (HU for CT).
#include <string>

#include "framework/render/transfer_function.h"

namespace stenomap::render {

// Reads the first preset of the file (or the one named `name`). Errors name the file
// and the key that is wrong.
TransferFunction1D read_paraview_preset(const std::string& path, const std::string& name = "");
void write_paraview_preset(const TransferFunction1D& tf, const std::string& path);
std::string to_paraview_json(const TransferFunction1D& tf);

}  // namespace stenomap::render
