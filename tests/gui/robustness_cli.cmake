# The GUI never hangs on bad input (issue 15, item 5): `aerotri --screenshot` on a damaged copy
# of a small synthetic survey must finish (ctest TIMEOUT 60 s; before the fix these waited
# forever for a pyramid that never came, or composited a 20000 x 20000 window), write the PNG
# and exit with the documented code.
# Variables: CASE, AEROTRI, CLI, CORRUPT, XVFB_RUN, OUT (per-test folder), SURVEY (the fixture's
# survey; CASE=survey makes it).

# Seconds one aerotri run may take; more means it hangs (the case fails).
set(RUN_TIMEOUT 55)
if(CASE STREQUAL "size-huge")
  set(RUN_TIMEOUT 110)  # a 4096 x 4096 screenshot takes ~20-30 s with Mesa's software renderer
endif()

function(run_aerotri out_rc out_err)
  # xvfb-run exits 5 when it cannot remove its temporary directory after the command ended (a
  # race under ctest -j): that is not aerotri's exit code, so such a run is repeated. One repeat
  # was not enough on the loaded CI machine (two 5s in a row, 2026-12-18): up to four attempts,
  # a pause between them.
  foreach(attempt 1 2 3 4)
    execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 1920x1200x24" ${AEROTRI} ${ARGN}
                    RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out
                    TIMEOUT ${RUN_TIMEOUT})
    if(NOT rc EQUAL 5)
      break()
    endif()
    execute_process(COMMAND ${CMAKE_COMMAND} -E sleep 2)
  endforeach()
  set(${out_rc} ${rc} PARENT_SCOPE)
  set(${out_err} "${err}" PARENT_SCOPE)
endfunction()

function(expect rc err expected_rc pattern png)
  if(NOT "${rc}" STREQUAL "${expected_rc}")
    message(FATAL_ERROR "${CASE}: expected exit code ${expected_rc}, got ${rc}:\n${err}")
  endif()
  if(NOT pattern STREQUAL "" AND NOT err MATCHES "${pattern}")
    message(FATAL_ERROR "${CASE}: stderr does not match '${pattern}':\n${err}")
  endif()
  if(NOT png STREQUAL "")
    if(NOT EXISTS ${png})
      message(FATAL_ERROR "${CASE}: no screenshot ${png}:\n${err}")
    endif()
    file(SIZE ${png} size)
    if(size LESS 10000)
      message(FATAL_ERROR "${CASE}: ${png} is suspiciously small (${size} bytes)")
    endif()
  endif()
endfunction()

# Width and height of a PNG from its IHDR chunk.
function(png_size png out_w out_h)
  file(READ ${png} hex OFFSET 16 LIMIT 8 HEX)
  string(SUBSTRING ${hex} 0 8 w)
  string(SUBSTRING ${hex} 8 8 h)
  math(EXPR w "0x${w}")
  math(EXPR h "0x${h}")
  set(${out_w} ${w} PARENT_SCOPE)
  set(${out_h} ${h} PARENT_SCOPE)
endfunction()

if(CASE STREQUAL "survey")
  # 21 images of 722 x 471 px, a DEM, and one stored run (truth correspondences: 3 s instead of
  # a minute of feature matching; it stores no view selection, so the pair view stays empty:
  # tests/gui/test_gui_review.cc covers a pair with an unreadable image).
  file(REMOVE_RECURSE ${SURVEY})
  execute_process(COMMAND ${CLI} synth --preset demo --scale 0.05 --out ${SURVEY}
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "synth failed (${rc}): ${err}")
  endif()
  execute_process(COMMAND ${CLI} run ${SURVEY}/project.json --correspondences-from-truth
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "run failed (${rc}): ${err}")
  endif()
  return()
endif()

# Each case works on its own copy (the pyramid cache lives in the copy's workspace).
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
file(COPY ${SURVEY}/ DESTINATION ${OUT}/S PATTERN pyramids EXCLUDE)
set(P ${OUT}/S/project.json)
set(IMG ${OUT}/S/images/s01_003.tif)
set(png ${OUT}/shot.png)

function(corrupt mode file)
  execute_process(COMMAND ${CORRUPT} ${mode} ${file} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "corrupt_file ${mode} ${file} failed")
  endif()
endfunction()

if(CASE MATCHES "^image-(empty|text|truncate|garbage)$")
  # The image view shows an error tile naming the file and GDAL's reason; exit 1 (bad input)
  # after writing the screenshot.
  corrupt(${CMAKE_MATCH_1} ${IMG})
  run_aerotri(rc err --project ${P} --view image --image s01_003 --screenshot ${png}
              --size 1400x900)
  expect("${rc}" "${err}" 1 "Cannot read s01_003.tif: .*s01_003.tif: cannot read" ${png})
elseif(CASE STREQUAL "image-tile-garbage")
  # An image small enough to need no overviews (one pyramid tile), tiled and deflated, with
  # garbage in its pixel data: the pyramid opens, the tile read fails and is drawn as an
  # "unreadable tile"; exit 1 (was: a black tile and exit 0).
  execute_process(COMMAND ${GDAL_TRANSLATE} -q -of GTiff -co TILED=YES -co BLOCKXSIZE=128
                          -co BLOCKYSIZE=128 -co COMPRESS=DEFLATE -srcwin 0 0 240 200 ${IMG}
                          ${OUT}/small.tif RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "gdal_translate failed")
  endif()
  file(RENAME ${OUT}/small.tif ${IMG})
  corrupt(garbage ${IMG})
  run_aerotri(rc err --project ${P} --view image --image s01_003 --screenshot ${png}
              --size 1400x900)
  expect("${rc}" "${err}" 1 "tile\\(s\\) of image 's01_003' cannot be read" ${png})
elseif(CASE STREQUAL "views-garbage")
  # Views that do not show the damaged image finish normally (exit 0).
  corrupt(garbage ${IMG})
  foreach(view scene adjustment points adjacency)
    file(REMOVE ${png})
    run_aerotri(rc err --project ${P} --view ${view} --image s01_003 --screenshot ${png}
                --size 1400x900)
    expect("${rc}" "${err}" 0 "" ${png})
  endforeach()
elseif(CASE STREQUAL "size-huge")
  # Clamped to 4096 x 4096 with a message (was: no exit within a minute).
  run_aerotri(rc err --project ${P} --view image --screenshot ${png} --size 20000x20000)
  expect("${rc}" "${err}" 0 "larger than the maximum 4096x4096; using 4096x4096" ${png})
  png_size(${png} w h)
  if(NOT w EQUAL 4096 OR NOT h EQUAL 4096)
    message(FATAL_ERROR "${CASE}: screenshot is ${w}x${h}, expected 4096x4096")
  endif()
elseif(CASE STREQUAL "size-invalid")
  # Not a size: exit 1 with a message (was: silently the minimum window size, exit 0).
  foreach(size -5x-5 0x0 abc 1600x 99999999999x10)
    run_aerotri(rc err --project ${P} --view image --screenshot ${png} --size ${size})
    expect("${rc}" "${err}" 1 "is not a window size" "")
  endforeach()
elseif(CASE MATCHES "^dem-(truncate|text)$")
  # A damaged DEM: the 3D view is drawn without it and says why; exit 0.
  corrupt(${CMAKE_MATCH_1} ${OUT}/S/dem/srtm90.tif)
  run_aerotri(rc err --project ${P} --view scene --screenshot ${png} --size 1400x900)
  expect("${rc}" "${err}" 0 "DEM not shown: .*srtm90.tif" ${png})
elseif(CASE MATCHES "^workspace-(text|garbage)$")
  # A damaged workspace database: the project opens, the runs are not listed, the view is
  # drawn; exit 0.
  set(db ${OUT}/S/workspace/aerotri.db)
  file(REMOVE ${db}-wal ${db}-shm)
  corrupt(${CMAKE_MATCH_1} ${db})
  foreach(view scene adjustment)
    file(REMOVE ${png})
    run_aerotri(rc err --project ${P} --view ${view} --screenshot ${png} --size 1400x900)
    expect("${rc}" "${err}" 0 "" ${png})
  endforeach()
else()
  message(FATAL_ERROR "unknown CASE ${CASE}")
endif()
message(STATUS "${CASE}: ok")
