# Generation time of every synth preset at its default scale (issue #4).
aerotri_add_gtest(bench_synth SOURCES bench_synth.cc LINK aerotri_synth LABELS bench TIMEOUT 3600)
