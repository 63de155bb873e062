# The README's "may include" table, checked over every #include of the tree; and the
# checker itself, on a fixture tree with four known breaks.
add_test(NAME "layout: every #include keeps the README's may-include table"
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.py ${PROJECT_SOURCE_DIR})
add_test(NAME "layout: the include checker finds each break of a fixture tree"
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.py
                 ${CMAKE_CURRENT_SOURCE_DIR}/broken_tree ${PROJECT_SOURCE_DIR}/README.md --expect-breaks 4)
