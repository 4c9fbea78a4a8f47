aerotri_core_module(geo
  SOURCES crs.cc geodesy.cc georeference.cc
  DEPENDS aerotri_util Eigen3::Eigen
  PRIVATE_DEPENDS PROJ::proj aerotri::geographiclib)
