# methods/: the research itself. One folder, one library target.
stenomap_layer(methods framework)
foreach(sub hessian measures lumen tf texture)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
