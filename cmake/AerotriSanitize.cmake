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
