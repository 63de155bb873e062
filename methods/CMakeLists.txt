# methods/: the research itself. One folder, one library target.
foreach(sub hessian measures tf texture)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
