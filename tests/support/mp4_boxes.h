#pragma once
// The top-level boxes of an MP4 file (ISO/IEC 14496-12, 4.2): each starts with a 32-bit
// big-endian size and a four-character type; size 1 means a 64-bit size follows, size 0
// that the box runs to the end of the file.

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace adam::testing {

struct Mp4Box {
  std::string type;        ///< "ftyp", "moov", "mdat", ...
  std::uint64_t offset = 0;  ///< bytes from the start of the file
  std::uint64_t size = 0;    ///< bytes, header included
};

/// The boxes in file order; empty if the file cannot be read. A box that claims more
/// bytes than the file holds ends the walk with a box of type "!bad".
inline std::vector<Mp4Box> mp4_top_level_boxes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<Mp4Box> boxes;
  if (!in) return boxes;
  in.seekg(0, std::ios::end);
  const auto length = static_cast<std::uint64_t>(in.tellg());
  std::uint64_t at = 0;
  const auto big_endian = [](const unsigned char* b, int n) {
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i) v = (v << 8) | b[i];
    return v;
  };
  while (at + 8 <= length) {
    unsigned char head[16] = {};
    in.seekg(static_cast<std::streamoff>(at));
    in.read(reinterpret_cast<char*>(head), 8);
    std::uint64_t size = big_endian(head, 4);
    const std::string type(reinterpret_cast<const char*>(head) + 4, 4);
    if (size == 1) {
      in.read(reinterpret_cast<char*>(head) + 8, 8);
      size = big_endian(head + 8, 8);
    } else if (size == 0) {
      size = length - at;
    }
    if (size < 8 || at + size > length) {
      boxes.push_back({"!bad", at, size});
      break;
    }
    boxes.push_back({type, at, size});
    at += size;
  }
  return boxes;
}

/// The types joined with spaces: "ftyp moov mdat".
inline std::string box_types(const std::vector<Mp4Box>& boxes) {
  std::string out;
  for (const auto& b : boxes) out += (out.empty() ? "" : " ") + b.type;
  return out;
}

}  // namespace adam::testing
