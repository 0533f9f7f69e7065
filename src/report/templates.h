#pragma once
// The report's page templates, stylesheet and scripts (templates/), and the third-party
// scripts its pages load (three.js r111 from Debian's libjs-three), compiled into the
// binary so that `adam report` works from any folder and needs no files at run time.

#include <string_view>
#include <vector>

#include "core/embedded.h"

namespace adam::report {

const std::vector<core::EmbeddedFile>& embedded_templates();

/// The text of templates/`name` ("report.html", "style.css").
std::string_view template_text(std::string_view name);

const std::vector<core::EmbeddedFile>& embedded_libraries();

/// The text of a third-party script ("three.min.js", "OrbitControls.js").
std::string_view library_text(std::string_view name);

}  // namespace adam::report
