#pragma once
// Reading the report's XHTML and SVG back in tests with libxml2's XML parser: a document
// that is not well-formed fails to parse, and XPath finds what a page links to.

#include <libxml/parser.h>
#include <libxml/xpath.h>

#include <memory>
#include <string>
#include <vector>

namespace adam::testing {

class XmlDocument {
 public:
  /// Parses `text` strictly (no network, no entity loading); check ok() and error().
  explicit XmlDocument(const std::string& text, const std::string& name = "document") {
    xmlResetLastError();
    m_doc = xmlReadMemory(text.data(), static_cast<int>(text.size()), name.c_str(), "UTF-8",
                          XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
    if (!m_doc) {
      const xmlError* e = xmlGetLastError();
      m_error = e && e->message ? name + ":" + std::to_string(e->line) + ": " + e->message : name + ": not XML";
    }
  }
  ~XmlDocument() {
    if (m_doc) xmlFreeDoc(m_doc);
  }
  XmlDocument(const XmlDocument&) = delete;
  XmlDocument& operator=(const XmlDocument&) = delete;

  bool ok() const { return m_doc != nullptr; }
  const std::string& error() const { return m_error; }

  /// The string value of every node `xpath` selects (attributes give their value,
  /// elements their text), in document order.
  std::vector<std::string> values(const std::string& xpath) const {
    std::vector<std::string> out;
    if (!m_doc) return out;
    std::unique_ptr<xmlXPathContext, void (*)(xmlXPathContextPtr)> ctx(xmlXPathNewContext(m_doc),
                                                                         xmlXPathFreeContext);
    std::unique_ptr<xmlXPathObject, void (*)(xmlXPathObjectPtr)> result(
        xmlXPathEvalExpression(reinterpret_cast<const xmlChar*>(xpath.c_str()), ctx.get()), xmlXPathFreeObject);
    if (!result || !result->nodesetval) return out;
    for (int i = 0; i < result->nodesetval->nodeNr; ++i) {
      xmlChar* s = xmlNodeGetContent(result->nodesetval->nodeTab[i]);
      out.emplace_back(s ? reinterpret_cast<const char*>(s) : "");
      xmlFree(s);
    }
    return out;
  }

  std::size_t count(const std::string& xpath) const { return values(xpath).size(); }

 private:
  xmlDocPtr m_doc = nullptr;
  std::string m_error;
};

/// Vertices in an SVG polyline's points attribute ("1,2 3,4" has 2).
inline int polyline_vertices(const std::string& points) {
  int n = 0;
  bool in_pair = false;
  for (const char c : points) {
    if (c == ' ') in_pair = false;
    else if (!in_pair) {
      in_pair = true;
      ++n;
    }
  }
  return n;
}

}  // namespace adam::testing
