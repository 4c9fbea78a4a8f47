// Writes the GUI test block (tests/gui/test_project.h) into a folder: make_gui_test_block DIR
#include <cstdio>

#include "tests/gui/test_project.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_gui_test_block DIR\n");
    return 1;
  }
  const auto block = aerotri::testing::MakeTestBlock(argv[1]);
  std::printf("%s\n", block.project_file.c_str());
  return 0;
}
