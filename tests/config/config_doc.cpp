// Prints the Markdown reference of every config key (docs/config.md is this output):
//   config_doc            -> stdout
//   config_doc FILE       -> writes FILE (the config_doc_update target does this)
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "granhydro/config/config_file.hpp"

int main(int argc, char** argv) {
  const std::string md = granhydro::config_reference_markdown();
  if (argc < 2) {
    std::fwrite(md.data(), 1, md.size(), stdout);
    return 0;
  }
  std::FILE* f = std::fopen(argv[1], "wb");
  if (!f) {
    std::fprintf(stderr, "config_doc: cannot write %s: %s\n", argv[1], std::strerror(errno));
    return 1;
  }
  const bool ok = std::fwrite(md.data(), 1, md.size(), f) == md.size();
  return (std::fclose(f) == 0 && ok) ? 0 : 1;
}
