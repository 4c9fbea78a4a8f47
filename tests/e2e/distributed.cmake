# Issue 19: `mpirun -np 3 aerotri-cli run --distributed` equals the single-process run
# (features, matches, report.json); a failing rank is named with its host and item; a killed
# rank leaves the workspace as it was. Only in builds with AEROTRI_MPI.
if(AEROTRI_MPI AND TARGET aerotri_synth)
  aerotri_add_gtest(test_e2e_distributed SOURCES test_e2e_distributed.cc
                    LINK aerotri_synth nlohmann_json::nlohmann_json SQLite::SQLite3 LABELS e2e
                         TIMEOUT 300)
  target_compile_definitions(test_e2e_distributed PRIVATE AEROTRI_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(test_e2e_distributed aerotri-cli)
endif()
