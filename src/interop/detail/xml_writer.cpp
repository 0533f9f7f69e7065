#include "interop/detail/xml_writer.h"

#include "core/numbers.h"
#include "core/xml.h"

namespace adam::interop::detail {

std::string number(double value) {
  // negative zero reads back the same, but "-0" in a file only puzzles its reader
  return core::format_double(value == 0.0 ? 0.0 : value);
}

std::string numbers(const core::Vec3& v) { return number(v.x()) + " " + number(v.y()) + " " + number(v.z()); }

XmlWriter::XmlWriter() : m_text("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n") {}

void XmlWriter::start_tag(std::string_view tag, const Attributes& attributes) {
  m_text.append(2 * m_open.size(), ' ');
  m_text += '<';
  m_text += tag;
  for (const auto& [name, value] : attributes) {
    m_text += ' ';
    m_text += name;
    m_text += "=\"";
    m_text += core::escape_xml(value);
    m_text += '"';
  }
}

void XmlWriter::open(std::string_view tag, const Attributes& attributes) {
  start_tag(tag, attributes);
  m_text += ">\n";
  m_open.emplace_back(tag);
}

void XmlWriter::close() {
  const std::string tag = std::move(m_open.back());
  m_open.pop_back();
  m_text.append(2 * m_open.size(), ' ');
  m_text += "</" + tag + ">\n";
}

void XmlWriter::leaf(std::string_view tag, const Attributes& attributes) {
  start_tag(tag, attributes);
  m_text += "/>\n";
}

void XmlWriter::comment(std::string_view text) {
  m_text.append(2 * m_open.size(), ' ');
  m_text += "<!-- ";
  m_text += text;
  m_text += " -->\n";
}

}  // namespace adam::interop::detail
