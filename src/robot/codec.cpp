#include "robot/codec.h"

#include "robot/validate.h"

namespace adam::robot {

namespace {
// 1 kind + 4 parent + 3 faces/orient + 4 doubles
constexpr std::size_t kModuleBytes = 1 + 4 + 3 + 4 * 8;
}  // namespace

void write_robot(core::ByteWriter& out, const Robot& robot) {
  out.str(robot.name);
  out.u32(static_cast<std::uint32_t>(robot.modules.size()));
  for (const auto& m : robot.modules) {
    out.u8(static_cast<std::uint8_t>(m.kind));
    out.i32(m.parent);
    out.u8(static_cast<std::uint8_t>(m.parent_face));
    out.u8(static_cast<std::uint8_t>(m.child_face));
    out.u8(static_cast<std::uint8_t>(m.orient));
    out.f64(m.angle);
    out.f64(m.amplitude);
    out.f64(m.frequency);
    out.f64(m.phase);
  }
}

Robot read_robot(core::ByteReader& in) {
  Robot r;
  r.name = in.str();
  const std::uint32_t n = in.u32();
  // a count the remaining input cannot hold is malformed, not a huge allocation
  if (!in.ok() || n > in.remaining() / kModuleBytes) {
    in.fail();
    return {};
  }
  r.modules.resize(n);
  for (auto& m : r.modules) {
    const std::uint8_t kind = in.u8();
    m.kind = static_cast<Kind>(kind < kKindCount ? kind : 0);
    if (kind >= kKindCount) in.fail();
    m.parent = in.i32();
    m.parent_face = in.u8();
    m.child_face = in.u8();
    m.orient = in.u8();
    m.angle = in.f64();
    m.amplitude = in.f64();
    m.frequency = in.f64();
    m.phase = in.f64();
  }
  if (!in.ok() || (n > 0 && !validate_structure(r).empty())) {
    in.fail();
    return {};
  }
  return r;
}

std::string encode_robot(const Robot& robot) {
  core::ByteWriter out;
  write_robot(out, robot);
  return out.take();
}

std::optional<Robot> decode_robot(std::string_view bytes) {
  core::ByteReader in(bytes);
  Robot r = read_robot(in);
  if (!in.ok() || !in.at_end()) return std::nullopt;
  return r;
}

}  // namespace adam::robot
