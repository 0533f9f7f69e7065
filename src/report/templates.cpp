#include "report/templates.h"

#include <stdexcept>
#include <string>

namespace adam::report {

std::string_view template_text(std::string_view name) {
  for (const auto& t : embedded_templates())
    if (t.name == name) return t.text;
  // the names are the program's own, so a missing one is a build error, not bad input
  throw std::logic_error("no template '" + std::string(name) + "' compiled into adam");
}

std::string_view library_text(std::string_view name) {
  for (const auto& t : embedded_libraries())
    if (t.name == name) return t.text;
  throw std::logic_error("no library '" + std::string(name) + "' compiled into adam");
}

}  // namespace adam::report
