#pragma once
// A compact binary form of a Robot: what travels to a worker process and what a
// checkpoint stores. Exact: decode(encode(r)) is identical to r, bit for bit.

#include <optional>
#include <string>
#include <string_view>

#include "core/bytes.h"
#include "robot/robot.h"

namespace adam::robot {

void write_robot(core::ByteWriter& out, const Robot& robot);

/// Reads a robot; on a malformed one (kind, face or orient out of range, a parent that
/// breaks preorder, a count beyond the input) marks `in` failed and returns an empty robot.
Robot read_robot(core::ByteReader& in);

std::string encode_robot(const Robot& robot);

/// The robot, or nullopt when `bytes` is not exactly one encoded robot.
std::optional<Robot> decode_robot(std::string_view bytes);

}  // namespace adam::robot
