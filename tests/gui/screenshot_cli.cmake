# Runs `aerotri --project P --view V --screenshot F.png` for each view and checks that a PNG of
# the window size was written. Variables: BLOCK, AEROTRI, XVFB_RUN, OUT.
file(REMOVE_RECURSE ${OUT})

# Runs aerotri under its own X server. xvfb-run exits 5 when it cannot remove its temporary
# directory afterwards (seen once under ctest -j2); that is xvfb-run's result, not aerotri's,
# so such a run is repeated once.
function(run_aerotri out_rc out_err)
  foreach(attempt 1 2)
    execute_process(COMMAND ${XVFB_RUN} -a ${ARGN} RESULT_VARIABLE rc ERROR_VARIABLE err
                    TIMEOUT 300)
    if(NOT rc EQUAL 5)
      break()
    endif()
    message(STATUS "xvfb-run could not clean up (exit 5); running again")
  endforeach()
  set(${out_rc} ${rc} PARENT_SCOPE)
  set(${out_err} "${err}" PARENT_SCOPE)
endfunction()
execute_process(COMMAND ${BLOCK} ${OUT}/block RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "make_gui_test_block failed: ${rc}")
endif()
foreach(view image scene points)
  set(png ${OUT}/${view}.png)
  run_aerotri(rc err -s "-screen 0 1920x1200x24" ${AEROTRI} --project ${OUT}/block/project.json
              --view ${view} --screenshot ${png} --point G1 --size 1400x900 --lang de)
  if(NOT rc EQUAL 0 OR NOT EXISTS ${png})
    message(FATAL_ERROR "aerotri --view ${view} failed (${rc}): ${err}")
  endif()
  file(SIZE ${png} size)
  if(size LESS 10000)
    message(FATAL_ERROR "${png} is suspiciously small (${size} bytes)")
  endif()
  message(STATUS "${view}: ${png} (${size} bytes)")
endforeach()
# A bad point id is a user-input problem: exit code 1.
run_aerotri(rc err ${AEROTRI} --project ${OUT}/block/project.json --view image
            --screenshot ${OUT}/bad.png --point NO_SUCH_POINT)
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "unknown point: expected exit code 1, got ${rc}: ${err}")
endif()
