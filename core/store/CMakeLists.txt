aerotri_core_module(store
  SOURCES workspace.cc workspace_lock.cc
  DEPENDS aerotri_util
  PRIVATE_DEPENDS SQLite::SQLite3)
