#pragma once
// The syntax tree of one Adam script, as written: parts stay parts, names stay names.
// `adam fmt` prints it back; build() turns it into a robot::Robot.

#include <string>
#include <vector>

#include "robot/module.h"
#include "script/detail/lexer.h"

namespace adam::script {

/// A position in the source, 1-based; line 0 for syntax made by the program.
struct Loc {
  int line = 0;
  int column = 0;
};

/// The source tokens one printed line came from, for putting comments back. -1 when the
/// line was made by the program.
struct Span {
  int first = -1;
  int last = -1;
};

struct Attach;

/// `module NAME KIND [angle X] [{ attach... }]` or `use PART as NAME`.
struct Node {
  bool is_use = false;
  std::string name;  ///< the module's or the instance's name
  Loc name_loc;
  // module
  robot::Kind kind = robot::Kind::rigid;
  double angle = 0.0;  ///< deg
  Loc angle_loc;
  std::vector<Attach> children;
  Span header;  ///< "module ... {" (the whole module when it has no children)
  Span close;   ///< the closing '}'
  // use
  std::string part;
  Loc part_loc;

  Node() = default;
  Node(const Node&) = default;  ///< one call per level: for documents the parser made (kMaxNesting deep)
  Node(Node&&) noexcept = default;
  Node& operator=(const Node&) = default;
  Node& operator=(Node&&) noexcept = default;
  /// Frees the tree below without one call per level: a robot of any depth has a document.
  ~Node();
};

/// `Pp -> Pc [orient k] : node`
struct Attach {
  int parent_face = 0;
  int child_face = 0;
  int orient = 0;
  Loc parent_face_loc;
  Loc child_face_loc;
  Loc orient_loc;
  int first_token = -1;  ///< the parent face; the line runs on through node.header
  Node node;
};

struct Part {
  std::string name;
  Loc name_loc;
  Node root;
  Span header;  ///< "part NAME {"
  Span close;
};

enum class Field { amplitude, frequency, phase };

struct FieldValue {
  Field field = Field::amplitude;
  double value = 0.0;  ///< deg for amplitude and phase, Hz for frequency
  Loc loc;             ///< of the number
};

/// `default ...` or `SELECTOR ...`
struct Setting {
  bool is_default = false;
  std::vector<std::string> selector;  ///< segments; "*" matches any one
  Loc loc;
  std::vector<FieldValue> fields;
  Span span;
};

struct Document {
  std::string name;
  Loc name_loc;
  Span header;  ///< "robot NAME"
  std::vector<Part> parts;
  Node body;
  Loc body_loc;
  Span body_header;
  Span body_close;
  bool has_control = false;
  std::vector<Setting> control;
  Span control_header;
  Span control_close;

  // source layout, for printing comments back where they were
  std::vector<detail::Comment> comments;
  std::vector<bool> blank_before_token;  ///< (ntoken)
  std::vector<std::string> header_comments;  ///< lines printed first (documents made by the program)
};

std::string selector_text(const Setting& setting);

}  // namespace adam::script
