#include "report/svg.h"

#include <cmath>
#include <cstdio>

#include "core/xml.h"

namespace adam::report {

namespace {

const char* anchor_name(Anchor a) {
  switch (a) {
    case Anchor::start: return "start";
    case Anchor::middle: return "middle";
    case Anchor::end: return "end";
  }
  return "start";
}

std::string stroke_attributes(const Stroke& s) {
  std::string out = " stroke=\"" + core::escape_xml(s.colour) + "\" stroke-width=\"" + svg_number(s.width) + "\"";
  if (!s.dash.empty()) out += " stroke-dasharray=\"" + core::escape_xml(s.dash) + "\"";
  return out;
}

}  // namespace

double text_width(std::string_view text, double size) {
  double em = 0.0;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x80) {
      if ((u & 0xC0) == 0x80) continue;  // a UTF-8 continuation byte: the letter is counted once
      em += 0.6;
    } else if (std::string_view("iljtfr.,;:'|!() ").find(c) != std::string_view::npos)
      em += 0.3;
    else if (c == 'm' || c == 'w' || c == 'M' || c == 'W')
      em += 0.85;
    else if (c >= 'A' && c <= 'Z')
      em += 0.68;
    else
      em += 0.56;
  }
  return em * size;
}

std::string svg_number(double value) {
  if (!std::isfinite(value)) return "0";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.2f", value);
  std::string s = buf;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

Svg::Svg(int width, int height, std::string_view title) : m_width(width), m_height(height), m_title(title) {}

void Svg::rect(double x, double y, double w, double h, std::string_view fill, const Stroke* stroke,
               std::string_view kind, std::string_view label) {
  m_body += "<rect";
  if (!kind.empty()) m_body += " class=\"" + core::escape_xml(kind) + "\" data-label=\"" + core::escape_xml(label) + "\"";
  m_body += " x=\"" + svg_number(x) + "\" y=\"" + svg_number(y) + "\" width=\"" + svg_number(w) +
            "\" height=\"" + svg_number(h) + "\" fill=\"" + core::escape_xml(fill) + "\"" +
            (stroke ? stroke_attributes(*stroke) : std::string()) + "/>\n";
}

void Svg::line(double x1, double y1, double x2, double y2, const Stroke& stroke) {
  m_body += "<line x1=\"" + svg_number(x1) + "\" y1=\"" + svg_number(y1) + "\" x2=\"" + svg_number(x2) +
            "\" y2=\"" + svg_number(y2) + "\"" + stroke_attributes(stroke) + "/>\n";
}

void Svg::polyline(const std::vector<Point>& points, const Stroke& stroke, std::string_view kind,
                   std::string_view label) {
  std::string coords;
  for (const auto& p : points) {
    if (!coords.empty()) coords += ' ';
    coords += svg_number(p.x) + "," + svg_number(p.y);
  }
  m_body += "<polyline class=\"" + core::escape_xml(kind) + "\" data-label=\"" + core::escape_xml(label) + "\" points=\"" +
            coords + "\" fill=\"none\"" + stroke_attributes(stroke) +
            " stroke-linejoin=\"round\" stroke-linecap=\"round\"/>\n";
}

void Svg::polygon(const std::vector<Point>& points, std::string_view fill, double opacity, std::string_view kind,
                  std::string_view label) {
  std::string coords;
  for (const auto& p : points) {
    if (!coords.empty()) coords += ' ';
    coords += svg_number(p.x) + "," + svg_number(p.y);
  }
  m_body += "<polygon class=\"" + core::escape_xml(kind) + "\" data-label=\"" + core::escape_xml(label) + "\" points=\"" + coords +
            "\" fill=\"" + core::escape_xml(fill) + "\" fill-opacity=\"" + svg_number(opacity) + "\" stroke=\"none\"/>\n";
}

void Svg::circle(double cx, double cy, double r, std::string_view fill, const Stroke* stroke, std::string_view kind,
                 std::string_view label) {
  m_body += "<circle";
  if (!kind.empty()) m_body += " class=\"" + core::escape_xml(kind) + "\" data-label=\"" + core::escape_xml(label) + "\"";
  m_body += " cx=\"" + svg_number(cx) + "\" cy=\"" + svg_number(cy) + "\" r=\"" + svg_number(r) + "\" fill=\"" +
            core::escape_xml(fill) + "\"" + (stroke ? stroke_attributes(*stroke) : std::string()) + "/>\n";
}

void Svg::text(double x, double y, std::string_view text, const TextStyle& style) {
  m_body += "<text x=\"" + svg_number(x) + "\" y=\"" + svg_number(y) + "\" font-size=\"" + svg_number(style.size) +
            "\" text-anchor=\"" + anchor_name(style.anchor) + "\" fill=\"" + core::escape_xml(style.colour) + "\"";
  if (style.bold) m_body += " font-weight=\"600\"";
  if (style.rotate != 0.0)
    m_body += " transform=\"rotate(" + svg_number(style.rotate) + " " + svg_number(x) + " " + svg_number(y) + ")\"";
  m_body += ">" + core::escape_xml(text) + "</text>\n";
}

std::string Svg::str() const {
  const std::string w = std::to_string(m_width);
  const std::string h = std::to_string(m_height);
  // fonts the reader has: the plots load nothing
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + w + "\" height=\"" + h + "\" viewBox=\"0 0 " + w +
         " " + h + "\" font-family=\"'Helvetica Neue', Helvetica, Arial, 'Liberation Sans', 'DejaVu Sans', sans-serif\">\n" +
         "<title>" + core::escape_xml(m_title) + "</title>\n" + "<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n" +
         m_body + "</svg>\n";
}

}  // namespace adam::report
