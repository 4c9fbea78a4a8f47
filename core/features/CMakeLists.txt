# core/features: tiled OpenCV SIFT (GDAL windows), the incremental features stage.
aerotri_core_module(features
  SOURCES sift.cc
  DEPENDS aerotri_store aerotri_util
  PRIVATE_DEPENDS aerotri::opencv GDAL::GDAL Threads::Threads)
