aerotri_add_gtest(test_dem SOURCES test_dem_raster.cc LINK aerotri_dem GDAL::GDAL LABELS unit)
