#pragma once
// Text -> Document. Syntax errors and values out of range become diagnostics with file,
// line and column; the parser skips to the next attachment, setting or section after
// an error so that one run reports up to kMaxErrors independent problems.

#include <string_view>

#include "core/result.h"
#include "script/ast.h"

namespace adam::script {

inline constexpr int kMaxErrors = 20;

core::Result<Document> parse(std::string_view text, const std::string& file);

}  // namespace adam::script
