#include "cli/output_files.h"

#include <fstream>

#include "exact/input_error.h"

namespace pbound {

void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  if (!out) throw InputError("--proof-log", "cannot write '" + path + "'");
  out << text;
}

}  // namespace pbound
