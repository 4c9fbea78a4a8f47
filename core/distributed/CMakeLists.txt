# core/distributed (issue 19): features and matching over the ranks of an MPI job (aerotri-cli
# run --distributed). Built only with AEROTRI_MPI; MPI stays private to this module, and only
# aerotri-cli links it (not the aerotri_core aggregate, so the GUI and the tests do not).
if(AEROTRI_MPI)
  aerotri_core_module(distributed
    SOURCES session.cc executor.cc
    DEPENDS aerotri_pipeline aerotri_matching aerotri_features aerotri_project aerotri_util
    PRIVATE_DEPENDS MPI::MPI_CXX Threads::Threads nlohmann_json::nlohmann_json)
endif()
