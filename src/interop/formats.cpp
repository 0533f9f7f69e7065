#include "interop/formats.h"

#include <algorithm>
#include <cctype>

#include "interop/body_tree.h"
#include "interop/mjcf.h"
#include "interop/urdf.h"

namespace adam::interop {

std::string_view format_name(Format format) { return format == Format::mjcf ? "MJCF" : "URDF"; }

std::optional<Format> format_from_path(std::string_view path) {
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of('/');
  if (dot == std::string_view::npos || (slash != std::string_view::npos && dot < slash)) return std::nullopt;
  std::string ext(path.substr(dot + 1));
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == "xml" || ext == "mjcf") return Format::mjcf;
  if (ext == "urdf") return Format::urdf;
  return std::nullopt;
}

core::Result<std::string> export_robot(Format format, const robot::Robot& robot, const std::vector<std::string>& paths,
                                       const sim::Settings& settings) {
  auto tree = body_tree(robot, paths, settings);
  if (!tree) return tree.diagnostics();
  return format == Format::mjcf ? write_mjcf(*tree) : write_urdf(*tree);
}

}  // namespace adam::interop
