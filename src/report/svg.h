#pragma once
// A small writer of SVG documents for the report's plots. Coordinates are in px with the
// origin at the top left; every text and attribute value is XML-escaped, so a label can
// hold any user string.

#include <string>
#include <string_view>
#include <vector>

namespace adam::report {

struct Point {
  double x = 0.0;
  double y = 0.0;
};

/// A number as an SVG coordinate: two decimals at most, no trailing zeros ("12.5").
std::string svg_number(double value);

/// About how wide `text` is at `size` px in the plots' sans-serif fonts (Helvetica's
/// widths by class of letter), for laying out legends.
double text_width(std::string_view text, double size);

struct Stroke {
  std::string colour = "#000";
  double width = 1.0;        ///< px
  std::string dash;          ///< stroke-dasharray, empty for a solid line
};

enum class Anchor { start, middle, end };

struct TextStyle {
  double size = 12.0;        ///< px
  Anchor anchor = Anchor::start;
  std::string colour = "#222";
  bool bold = false;
  double rotate = 0.0;       ///< deg, about the text's anchor point
};

class Svg {
 public:
  Svg(int width, int height, std::string_view title);

  /// A rectangle; a non-empty `kind` becomes its class and `label` its data-label.
  void rect(double x, double y, double w, double h, std::string_view fill, const Stroke* stroke = nullptr,
            std::string_view kind = {}, std::string_view label = {});
  void line(double x1, double y1, double x2, double y2, const Stroke& stroke);
  /// A polyline through `points`; `kind` becomes its class (e.g. "series"), `label` a
  /// data-label attribute that names the data it draws.
  void polyline(const std::vector<Point>& points, const Stroke& stroke, std::string_view kind,
                std::string_view label);
  /// A circle; a non-empty `kind` becomes its class and `label` its data-label.
  void circle(double cx, double cy, double r, std::string_view fill, const Stroke* stroke = nullptr,
              std::string_view kind = {}, std::string_view label = {});
  /// A filled polygon through `points`, `opacity` in [0, 1]; `kind` becomes its class
  /// and `label` its data-label, as for polyline.
  void polygon(const std::vector<Point>& points, std::string_view fill, double opacity, std::string_view kind,
               std::string_view label);
  void text(double x, double y, std::string_view text, const TextStyle& style);

  /// The finished document.
  std::string str() const;

 private:
  int m_width;
  int m_height;
  std::string m_title;
  std::string m_body;
};

}  // namespace adam::report
