# core/distributed (issue 19): the message byte format; MPI itself is tested end to end by
# tests/e2e/test_e2e_distributed (mpirun).
if(AEROTRI_MPI)
  aerotri_add_gtest(test_distributed SOURCES test_distributed.cc LINK aerotri_distributed
                    LABELS unit)
endif()
