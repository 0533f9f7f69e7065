#pragma once
// Text -> Document. Syntax errors and values out of range (script/limits.h) become
// diagnostics with file, line and column; the parser skips to the next attachment, setting
// or section after an error so that one run reports up to kMaxErrors independent problems.
// Nesting deeper than kMaxNesting stops it, so its recursion stays within that depth.

#include <string_view>

#include "core/result.h"
#include "script/ast.h"
#include "script/limits.h"

namespace adam::script {

core::Result<Document> parse(std::string_view text, const std::string& file);

/// The same for callers that go on with the diagnostics: they are moved into `diagnostics`
/// (left empty when the text parses) and the document, whole only then, is returned.
Document parse(std::string_view text, const std::string& file, core::Diagnostics& diagnostics);

}  // namespace adam::script
