# Plugin libraries register themselves through static objects. They are OBJECT
# libraries so that every registration is linked into the executables that use them
# (a static archive would drop the unreferenced registration objects).
function(stenomap_plugin_library name)
  add_library(${name} OBJECT ${ARGN})
endfunction()

# A plugin folder: every .cpp in it, globbed with CONFIGURE_DEPENDS, so adding a plugin is
# one new file (its STENOMAP_REGISTER_PLUGIN registers it; the next build re-globs).
function(stenomap_plugin_folder name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  list(SORT sources)
  stenomap_plugin_library(${name} ${sources})
endfunction()
