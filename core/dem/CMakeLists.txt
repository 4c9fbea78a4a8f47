# core/dem: DEM rasters (GDAL) in the computation frame, TIN + AABB queries (CGAL), views onto
# the scene. CGAL is included only in the .cc files named *_cgal.cc (slow to compile).
aerotri_core_module(dem
  SOURCES raster.cc
  DEPENDS aerotri_camera aerotri_geo aerotri_util Eigen3::Eigen
  PRIVATE_DEPENDS GDAL::GDAL PROJ::proj)
