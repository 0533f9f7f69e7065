#include "app/report_templates.h"

namespace adam::app {

std::string_view template_text(std::string_view name) {
  for (const auto& t : embedded_templates())
    if (t.name == name) return t.text;
  return {};
}

}  // namespace adam::app
