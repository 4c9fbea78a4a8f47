# Issue 19: features + matching wall time for 1, 2 and 4 MPI ranks and the bytes sent per
# image (mpirun ... aerotri-cli run --distributed --until matching). Only with AEROTRI_MPI.
if(AEROTRI_MPI AND TARGET aerotri_synth)
  aerotri_add_gtest(bench_distributed SOURCES bench_distributed.cc
                    LINK aerotri_synth nlohmann_json::nlohmann_json LABELS bench TIMEOUT 3600)
  target_compile_definitions(bench_distributed PRIVATE AEROTRI_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(bench_distributed aerotri-cli)
endif()
