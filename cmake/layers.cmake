# The layout rule of the README ("may include"), enforced by the compiler: each top-level
# folder compiles against an include root of its own, build/layers/<folder>/, that holds
# links to the folders it may include and to nothing else. A file of framework/ that
# includes "methods/..." does not compile. The finer rules inside framework/ (render/ and
# sweep/) are checked by the include-rules test (tests/layout).
#
#   stenomap_layer(<folder> [<folder it may include>...])
# called at the top of <folder>/CMakeLists.txt; applies to every target made there.
function(stenomap_layer layer)
  set(root ${CMAKE_BINARY_DIR}/layers/${layer})
  foreach(f ${layer} ${ARGN})
    get_filename_component(parent ${root}/${f} DIRECTORY)
    file(MAKE_DIRECTORY ${parent})
    if(NOT IS_SYMLINK ${root}/${f})
      file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${f} ${root}/${f} SYMBOLIC)
    endif()
  endforeach()
  include_directories(BEFORE ${root})
endfunction()
