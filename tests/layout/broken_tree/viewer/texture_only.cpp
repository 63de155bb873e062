// Fixture of the include-rules test (never compiled): viewer/ may include methods/texture only.
#include "methods/texture/features.h"
#include "methods/hessian/hessian_eigen.h"
