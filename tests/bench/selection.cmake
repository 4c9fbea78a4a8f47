# View selection on regular blocks of 1k..10k cameras (poses only), plane and DEM scenes.
# Target (issue #3): < 30 s for 10,000 cameras on the 2-core reference machine.
aerotri_add_gtest(bench_selection SOURCES bench_selection.cc LINK aerotri_selection
  LABELS bench TIMEOUT 1800)
