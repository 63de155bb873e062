# libFuzzer harnesses for the parsers a user can feed (docs/reliability.md), built only in
# the clang build of `make fuzz` (-DSTENOMAP_FUZZ=ON), which holds the ITK-free core and
# these harnesses (CMakeLists.txt). Seed corpora: tests/fuzz/corpus/<harness>/, from the
# shipped files.
if(NOT STENOMAP_FUZZ)
  return()
endif()
set(root ${PROJECT_SOURCE_DIR})
function(stenomap_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(fuzz_${name} fuzz_${name}.cpp ${F_SOURCES})
  target_include_directories(fuzz_${name} PRIVATE ${root})
  target_link_libraries(fuzz_${name} PRIVATE ${F_LIBS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endfunction()
stenomap_fuzzer(experiment LIBS stenomap_config)
stenomap_fuzzer(image_header SOURCES ${root}/framework/io/header_check.cpp LIBS stenomap_util)
stenomap_fuzzer(segment_grades SOURCES ${root}/eval/segment_grades.cpp LIBS stenomap_util)
stenomap_fuzzer(phantom_spec SOURCES ${root}/phantoms/spec.cpp ${root}/phantoms/yaml_reader.cpp ${root}/phantoms/centreline.cpp ${root}/phantoms/scene.cpp
                ${root}/phantoms/coronary_anatomy.cpp LIBS stenomap_config stenomap_volume Eigen3::Eigen)
set(render_yaml ${root}/framework/render/render_panel.cpp ${root}/framework/render/camera.cpp ${root}/framework/render/number_list.cpp
    ${root}/framework/render/transfer_function.cpp ${root}/framework/render/paraview_preset.cpp)
stenomap_fuzzer(view_state SOURCES ${root}/viewer/view_state.cpp ${root}/viewer/script.cpp ${render_yaml}
                LIBS stenomap_volume stenomap_registry yaml-cpp)
stenomap_fuzzer(figure SOURCES ${root}/framework/render/figure_file.cpp ${render_yaml} LIBS stenomap_volume stenomap_registry yaml-cpp)
stenomap_fuzzer(paraview_preset SOURCES ${root}/framework/render/paraview_preset.cpp ${root}/framework/render/transfer_function.cpp
                LIBS stenomap_volume)
