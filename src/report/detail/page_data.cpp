#include "report/detail/page_data.h"

#include <string>

#include "report/templates.h"

namespace adam::report::detail {

void add_partials(Data& page) {
  for (const char* name : {"page_head", "headline_list"})
    page.set(name, Data(kainjow::mustache::partial([name] { return std::string(template_text(std::string(name) + ".html")); })));
}

Data picture(const Picture& p) {
  Data d;
  d.set("src", p.src);
  d.set("width", std::to_string(p.width));
  d.set("height", std::to_string(p.height));
  d.set("alt", p.alt);
  return d;
}

Data links(const std::vector<Link>& links) {
  Data out = list();
  for (const auto& l : links) {
    Data x;
    x.set("href", l.href);
    x.set("label", l.label);
    out.push_back(x);
  }
  return out;
}

}  // namespace adam::report::detail
