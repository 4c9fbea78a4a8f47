aerotri_core_module(util
  SOURCES error.cc progress.cc log.cc strings.cc atomic_file.cc
  DEPENDS Threads::Threads)
