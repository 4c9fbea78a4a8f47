# Sanitizer and fuzzing builds (README, "Sanitizers and fuzzing").
#  AEROTRI_SANITIZE: AddressSanitizer + UndefinedBehaviorSanitizer on every target, -O1 -g.
#    Undefined behaviour aborts (-fno-sanitize-recover), so a finding fails its test.
#  AEROTRI_FUZZ (clang only; implies AEROTRI_SANITIZE): the harnesses in tests/fuzz are linked
#    with libFuzzer (-fsanitize=fuzzer) and the modules they read through are built with
#    coverage instrumentation (-fsanitize=fuzzer-no-link). Without it the harnesses are linked
#    with a small driver that replays their corpus (ctest label "fuzz").
# Both are for separate build folders: they change the flags of every object file.
option(AEROTRI_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(AEROTRI_FUZZ "Build the fuzz harnesses with libFuzzer (clang; implies AEROTRI_SANITIZE)"
       OFF)
if(AEROTRI_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "AEROTRI_FUZZ needs clang (libFuzzer): configure with "
                        "-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(AEROTRI_SANITIZE ON)
endif()
if(AEROTRI_SANITIZE)
  add_compile_options(-O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# aerotri_fuzz_instrument(TARGET...): coverage for libFuzzer in the code a harness reaches.
function(aerotri_fuzz_instrument)
  if(AEROTRI_FUZZ)
    foreach(t ${ARGN})
      target_compile_options(${t} PRIVATE -fsanitize=fuzzer-no-link)
    endforeach()
  endif()
endfunction()

# Exceptions for third-party code, each with its reason. Call after add_subdirectory(core).
function(aerotri_sanitize_exceptions)
  if(NOT AEROTRI_SANITIZE)
    return()
  endif()
  # CGAL 5.5's arrangement iterators (Arrangement_2_iterators.h, I_Filtered_const_iterator, in
  # every polygon-set operation: core/dem/polygon_set_cgal.cc Difference) static_cast a DCEL
  # Arr_face to the arrangement's derived Face type, which is not the object's dynamic type:
  # UBSan's vptr check stops there. The header code is not ours; the cast adds no data. The
  # other checks stay on in these files.
  file(GLOB cgal_sources ${PROJECT_SOURCE_DIR}/core/*/*_cgal.cc)
  foreach(f ${cgal_sources})
    get_filename_component(dir ${f} DIRECTORY)
    set_source_files_properties(${f} DIRECTORY ${dir} PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
  endforeach()
endfunction()
