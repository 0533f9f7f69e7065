#pragma once
// Text for XML documents (the report's SVG plots, the exported MJCF and URDF).

#include <string>
#include <string_view>

namespace adam::core {

/// `text` with & < > " ' escaped, for an attribute value or element text.
std::string escape_xml(std::string_view text);

}  // namespace adam::core
