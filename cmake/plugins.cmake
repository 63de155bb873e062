# Plugin libraries register themselves through static objects. They are OBJECT
# libraries so that every registration is linked into the executables that use them
# (a static archive would drop the unreferenced registration objects).
function(stenomap_plugin_library name)
  add_library(${name} OBJECT ${ARGN})
endfunction()
