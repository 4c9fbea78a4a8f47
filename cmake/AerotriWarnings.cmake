# Warning flags shared by every Aerotri target. Third-party headers are included as SYSTEM
# (imported targets), so their warnings do not reach us.
add_library(aerotri_warnings INTERFACE)
target_compile_options(aerotri_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>
  # Clang has no -Wshadow=local (its -Wshadow also flags members and globals).
  $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local>
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wnon-virtual-dtor -Woverloaded-virtual
    -Wno-missing-field-initializers>
  # GCC 12 reports -Wrestrict false positives inside libstdc++'s std::string at -O2 (GCC bug
  # 105651); they would break -Werror builds of correct code.
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
option(AEROTRI_WERROR "Treat warnings as errors" OFF)
if(AEROTRI_WERROR)
  target_compile_options(aerotri_warnings INTERFACE -Werror)
endif()
