#pragma once
// A small writer of indented XML text: elements, attributes and comments, every name and
// value escaped, numbers in the shortest form that reads back as the same double. The
// exporters need no XML library to write.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/math.h"

namespace adam::interop::detail {

using Attributes = std::vector<std::pair<std::string_view, std::string>>;

/// The shortest decimal that reads back as `value` ("0.03", "-1.5707963267948966").
std::string number(double value);

/// "x y z" of a vector, each as number().
std::string numbers(const core::Vec3& v);

class XmlWriter {
 public:
  /// Starts with the XML declaration.
  XmlWriter();

  /// <tag attributes...> and one level deeper.
  void open(std::string_view tag, const Attributes& attributes = {});
  /// </tag> of the innermost open element.
  void close();
  /// <tag attributes.../>
  void leaf(std::string_view tag, const Attributes& attributes = {});
  /// <!-- text --> (the text must not hold "--").
  void comment(std::string_view text);

  /// The document; every open element must be closed.
  const std::string& text() const { return m_text; }

 private:
  void start_tag(std::string_view tag, const Attributes& attributes);

  std::string m_text;
  std::vector<std::string> m_open;  ///< tags still open, outermost first
};

}  // namespace adam::interop::detail
