#pragma once
// A text file compiled into the binary (cmake/embed_text.cmake).

#include <string_view>

namespace adam::core {

struct EmbeddedFile {
  std::string_view name;  ///< the file's name, without folders
  std::string_view text;
};

}  // namespace adam::core
