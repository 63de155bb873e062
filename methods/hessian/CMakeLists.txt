# methods/hessian: Gaussian derivative kernels, the slab Hessian engine, eigenvalues.
add_library(stenomap_hessian STATIC gaussian_kernels.cpp hessian_eigen.cpp gl_hessian_eigen.cpp eigen_cache.cpp eigen_source.cpp
            itk_reference.cpp)
target_link_libraries(stenomap_hessian PUBLIC stenomap_volume stenomap_io stenomap_render TBB::tbb ${ITK_LIBRARIES}
  PRIVATE PkgConfig::EPOXY)
if(STENOMAP_SIMD_FLAGS)
  target_compile_options(stenomap_hessian PRIVATE ${STENOMAP_SIMD_FLAGS})
endif()
# -ffast-math lets GCC vectorise the per-voxel eigenvalue loop with glibc's vector
# acos/cos (libmvec); the engine has no NaN/Inf logic for it to break. Results are
# deterministic for a given build.
set_source_files_properties(hessian_eigen.cpp PROPERTIES COMPILE_OPTIONS "-ffast-math")
