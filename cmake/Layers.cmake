# The layering of the folders, declared where each library is defined:
#   velobench_layer(target folder [DEPENDS folder...])
# links the target to the libraries of the folders it may use and records them. After the last
# folder, velobench_check_layers() writes the graph to the build tree, and every build runs
# scripts/check-layering over it: a source file that includes a header of a folder its own folder
# does not depend on (directly or through others) fails the build, naming the file and the line.
function(velobench_layer target folder)
  cmake_parse_arguments(L "" "" "DEPENDS" ${ARGN})
  foreach(dep IN LISTS L_DEPENDS)
    target_link_libraries(${target} PUBLIC velobench_${dep})
  endforeach()
  string(REPLACE ";" " " deps "${L_DEPENDS}")
  set_property(GLOBAL APPEND PROPERTY VELOBENCH_LAYERS "${folder}: ${deps}")
endfunction()

function(velobench_check_layers)
  get_property(layers GLOBAL PROPERTY VELOBENCH_LAYERS)
  string(REPLACE ";" "\n" text "${layers}")
  file(WRITE ${CMAKE_BINARY_DIR}/layers.txt "${text}\n")
  add_custom_target(layering ALL
    COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check-layering ${CMAKE_BINARY_DIR}/layers.txt ${PROJECT_SOURCE_DIR}
    COMMENT "Checking the include layering of the folders (cmake/Layers.cmake)"
    VERBATIM)
endfunction()
