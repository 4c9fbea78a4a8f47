# Fuzz harnesses (issue 15 item 8): one LLVMFuzzerTestOneInput per input format, fuzz_<name>.cc,
# with its corpus in corpus/<name>/ (seed files and every crash found, kept as regressions).
#  - With AEROTRI_FUZZ (clang): libFuzzer binaries; fuzz with
#      build-fuzz/tests/fuzz/fuzz_<name> -max_total_time=600 tests/fuzz/corpus/<name>
#    (new inputs go to the first folder given: pass a scratch folder first to keep the seeds).
#  - Otherwise: each harness is linked with replay_main.cc, which runs every file of the folders
#    it is given.
# Either way ctest test fuzz_<name> (label "fuzz") runs the harness over its whole corpus.
set(AEROTRI_FUZZ_HARNESSES
  pose_csv control_csv gcp_list project_json settings_json exif xmp dem run_store)

# Coverage for libFuzzer in the modules the inputs go through.
aerotri_fuzz_instrument(aerotri_util aerotri_geo aerotri_camera aerotri_project aerotri_dem
                        aerotri_store aerotri_pipeline)

foreach(name ${AEROTRI_FUZZ_HARNESSES})
  set(target fuzz_${name})
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  add_executable(${target} fuzz_${name}.cc)
  if(name MATCHES "^(pose_csv|control_csv|gcp_list|exif|xmp)$")
    set(link aerotri_project)
  elseif(name STREQUAL "dem")
    set(link aerotri_dem)
  else()
    set(link aerotri_pipeline aerotri_store)
  endif()
  target_link_libraries(${target} PRIVATE ${link} GDAL::GDAL aerotri_warnings)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  if(AEROTRI_FUZZ)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    # -runs=0: execute the corpus, do not fuzz.
    add_test(NAME ${target} COMMAND ${target} -runs=0 -rss_limit_mb=2048 ${corpus})
  else()
    target_sources(${target} PRIVATE replay_main.cc)
    add_test(NAME ${target} COMMAND ${target} ${corpus})
  endif()
  set_tests_properties(${target} PROPERTIES LABELS "fuzz" TIMEOUT 300)
  aerotri_sanitizer_set(${target})
endforeach()
