#pragma once
// The pieces of template data that the run report's page and the experiment summary's page
// both fill in the same way (templates/report.html, templates/summary.html).

#include <kainjow/mustache.hpp>
#include <vector>

#include "report/page.h"

namespace adam::report::detail {

using Data = kainjow::mustache::data;

/// An empty list to push items onto.
inline Data list() { return Data(Data::type::list); }

/// An <img>: src, width, height, alt.
Data picture(const Picture& p);

/// Links as a list of href and label.
Data links(const std::vector<Link>& links);

}  // namespace adam::report::detail
