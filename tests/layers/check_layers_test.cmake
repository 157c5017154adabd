# Tests scripts/check_layers.cmake on small trees made here (WORK): a lower-layer include
# passes, and a higher-layer include, an include of a folderless header and a file
# outside every layer each fail with a message naming the file.
#   cmake -DCHECK=scripts/check_layers.cmake -DWORK=DIR -P check_layers_test.cmake
set(layers "geometry,maps,search")

# Makes a tree under WORK/NAME from pairs (path, include line) and runs the check on it;
# sets `rc` and `output`.
function(run_check name)
  set(tree ${WORK}/${name})
  file(REMOVE_RECURSE ${tree})
  set(args ${ARGN})
  while(args)
    list(POP_FRONT args path include)
    file(WRITE ${tree}/${path} "#pragma once\n\n${include}\n")
  endwhile()
  execute_process(COMMAND ${CMAKE_COMMAND} -DROOT=${tree} -DLAYERS=${layers} -P ${CHECK}
                  RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(rc ${result} PARENT_SCOPE)
  set(output "${out}${err}" PARENT_SCOPE)
endfunction()

function(expect_pass name)
  run_check(${name} ${ARGN})
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name}: expected the check to pass, got ${rc}:\n${output}")
  endif()
endfunction()

function(expect_failure name wanted)
  run_check(${name} ${ARGN})
  if(rc EQUAL 0)
    message(FATAL_ERROR "${name}: expected the check to fail, it passed:\n${output}")
  endif()
  string(FIND "${output}" "${wanted}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${name}: the message lacks \"${wanted}\":\n${output}")
  endif()
endfunction()

set(base planner/geometry/vec.h "#include <cmath>"
         planner/maps/bits.h "#include \"planner/geometry/vec.h\""
         planner/search/plan.h "#include \"planner/maps/bits.h\"")
expect_pass(lower_layers ${base}
            planner/search/plan.cc "#include \"planner/search/plan.h\"")
expect_failure(higher_layer
               "planner/geometry/bad.h: includes planner/search/plan.h of the higher layer search"
               ${base} planner/geometry/bad.h "#include \"planner/search/plan.h\"")
expect_failure(higher_layer_angle_brackets
               "planner/maps/bad.cc: includes planner/search/plan.h of the higher layer search"
               ${base} planner/maps/bad.cc "#  include <planner/search/plan.h>")
expect_failure(folderless_header "planner/maps/bad.h: includes planner/params.h, which is in no layer"
               ${base} planner/params.h "// no include" planner/maps/bad.h "#include \"planner/params.h\"")
expect_failure(file_outside_layers "planner/figures/plot.h: not in a layer folder"
               ${base} planner/figures/plot.h "#include \"planner/geometry/vec.h\"")
message(STATUS "check_layers: every case behaves")
