#pragma once
// Writing the files a command produces.
#include <string>

namespace pbound {

// Writes `text` to `path`. Throws InputError("--proof-log", ...) when the file cannot be opened.
void write_text_file(const std::string& path, const std::string& text);

}  // namespace pbound
