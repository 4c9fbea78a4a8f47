# core/selection: pose-based view selection (overlap O_ij on the ground plane or the DEM).
# CGAL is included only in candidates_cgal.cc.
aerotri_core_module(selection
  SOURCES selection.cc candidates_cgal.cc
  DEPENDS aerotri_dem aerotri_camera aerotri_util Eigen3::Eigen
  PRIVATE_DEPENDS CGAL::CGAL Threads::Threads)
