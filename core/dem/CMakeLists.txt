# core/dem: DEM rasters (GDAL) in the computation frame, TIN + AABB queries (CGAL), views onto
# the scene. CGAL is included only in the files named *_cgal.cc (slow to compile).
aerotri_core_module(dem
  SOURCES raster.cc surface_cgal.cc polygon.cc polygon_set_cgal.cc view.cc
  DEPENDS aerotri_camera aerotri_geo aerotri_util Eigen3::Eigen
  PRIVATE_DEPENDS GDAL::GDAL PROJ::proj CGAL::CGAL)
# Garland-Heckbert quadrics in CGAL's simplification need its Eigen support.
set_source_files_properties(surface_cgal.cc PROPERTIES COMPILE_DEFINITIONS CGAL_EIGEN3_ENABLED)
