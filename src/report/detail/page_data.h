#pragma once
// The pieces of template data that the run report's page, the experiment summary's page and
// the robot dossier fill in the same way (templates/report.html, summary.html, dossier.html).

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

/// The partials the pages share, from the templates compiled in: {{> page_head}} (the
/// <head> lines but the title: needs generator and stylesheet) and {{> headline_list}} (the
/// masthead's numbers: needs headline, a list of value and label).
void add_partials(Data& page);

}  // namespace adam::report::detail
