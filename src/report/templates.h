#pragma once
// The report's page template and stylesheet (templates/), compiled into the binary so
// that `adam report` works from any folder.

#include <string_view>
#include <vector>

#include "core/embedded.h"

namespace adam::report {

const std::vector<core::EmbeddedFile>& embedded_templates();

/// The text of templates/`name` ("report.html", "style.css").
std::string_view template_text(std::string_view name);

}  // namespace adam::report
