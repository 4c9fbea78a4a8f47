aerotri_add_gtest(test_dem SOURCES test_dem_raster.cc test_dem_surface.cc test_dem_view.cc
  LINK aerotri_dem GDAL::GDAL Threads::Threads LABELS unit)
