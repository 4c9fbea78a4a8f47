# Runs `aerotri --project P --view V --screenshot F.png` for each view and checks that a PNG of
# the window size was written. Variables: BLOCK, AEROTRI, XVFB_RUN, OUT.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${BLOCK} ${OUT}/block RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "make_gui_test_block failed: ${rc}")
endif()
foreach(view image scene points)
  set(png ${OUT}/${view}.png)
  execute_process(
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1920x1200x24" ${AEROTRI} --project ${OUT}/block/project.json
            --view ${view} --screenshot ${png} --point G1 --size 1400x900 --lang de
    RESULT_VARIABLE rc ERROR_VARIABLE err TIMEOUT 300)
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
execute_process(
  COMMAND ${XVFB_RUN} -a ${AEROTRI} --project ${OUT}/block/project.json --view image
          --screenshot ${OUT}/bad.png --point NO_SUCH_POINT
  RESULT_VARIABLE rc ERROR_QUIET TIMEOUT 300)
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "unknown point: expected exit code 1, got ${rc}")
endif()
