#pragma once
// A compact binary form of a Robot: what travels to a worker process and what a
// checkpoint stores. Exact: decode(encode(r)) is identical to r, bit for bit.

#include <optional>
#include <string>
#include <string_view>

#include "evo/bytes.h"
#include "robot/robot.h"

namespace adam::evo {

void write_robot(ByteWriter& out, const robot::Robot& robot);

/// Reads a robot; on a malformed one (kind, face or orient out of range, a parent that
/// breaks preorder, a count beyond the input) marks `in` failed and returns an empty robot.
robot::Robot read_robot(ByteReader& in);

std::string encode_robot(const robot::Robot& robot);

/// The robot, or nullopt when `bytes` is not exactly one encoded robot.
std::optional<robot::Robot> decode_robot(std::string_view bytes);

}  // namespace adam::evo
