// Fixture of the include-rules test (never compiled): framework/ including a folder above it.
#include "methods/measures/measure.h"
// framework/util including framework/render (a finer row of the table): a break too.
#include "framework/render/camera.h"
// Allowed: its own row.
#include "framework/volume/volume.h"
