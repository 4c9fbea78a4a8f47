# The adjustment's memory estimate against the peak resident set of a real adjustment (not in
# the sanitizer set: AddressSanitizer's shadow memory and redzones change what is measured).
aerotri_add_gtest(test_adjust_memory SOURCES test_adjust_memory.cc LINK aerotri_adjust LABELS e2e)
