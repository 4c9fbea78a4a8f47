// Damages a file the way the GUI robustness tests need (issue 15):
//   corrupt_file empty FILE      -> 0 bytes
//   corrupt_file text FILE       -> a line of text
//   corrupt_file truncate FILE   -> its first 30 % of bytes
//   corrupt_file garbage FILE    -> 10 % of its bytes, from one third on, replaced by
//                                   pseudo-random bytes (fixed seed: the same damage every run)
#include <cstdio>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: corrupt_file empty|text|truncate|garbage FILE\n");
    return 1;
  }
  const std::string mode = argv[1];
  const char* path = argv[2];
  std::vector<char> bytes;
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      std::fprintf(stderr, "corrupt_file: cannot read %s\n", path);
      return 1;
    }
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  if (mode == "empty") {
    bytes.clear();
  } else if (mode == "text") {
    const std::string text = "This is a text file, not an image.\n";
    bytes.assign(text.begin(), text.end());
  } else if (mode == "truncate") {
    bytes.resize(bytes.size() * 3 / 10);
  } else if (mode == "garbage") {
    std::mt19937 rng(15);
    const size_t from = bytes.size() / 3, n = bytes.size() / 10;
    for (size_t i = from; i < from + n && i < bytes.size(); ++i)
      bytes[i] = static_cast<char>(rng() & 0xFF);
  } else {
    std::fprintf(stderr, "corrupt_file: unknown mode %s\n", mode.c_str());
    return 1;
  }
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) {
    std::fprintf(stderr, "corrupt_file: cannot write %s\n", path);
    return 1;
  }
  return 0;
}
