aerotri_core_module(camera
  SOURCES intrinsics.cc pose.cc attitude.cc mounting.cc
  DEPENDS aerotri_geo Eigen3::Eigen)
