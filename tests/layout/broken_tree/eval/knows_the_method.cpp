// Fixture of the include-rules test (never compiled): scoring must not know the method it judges.
#include "methods/measures/stenosis_map.h"
#include "framework/io/image_io.h"
