#pragma once
// Little-endian binary writing and bounds-checked reading, for the worker pipes and the
// checkpoints. Doubles travel as their 64-bit patterns, so they come back exactly (signed
// zeros and NaN payloads included).

#include <cstdint>
#include <string>
#include <string_view>

namespace adam::core {

class ByteWriter {
 public:
  void u8(std::uint8_t v) { m_out.push_back(static_cast<char>(v)); }
  void u32(std::uint32_t v);
  void u64(std::uint64_t v);
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void i64(std::int64_t v) { u64(static_cast<std::uint64_t>(v)); }
  void f64(double v);
  /// A length (u32) and the bytes.
  void str(std::string_view s);
  void raw(std::string_view s) { m_out.append(s); }

  const std::string& bytes() const { return m_out; }
  std::string take() { return std::move(m_out); }

 private:
  std::string m_out;
};

/// Reads from a view it does not own. A read past the end returns 0 (or "") and sets
/// the reader failed for good, so a caller may read a whole record and check once.
class ByteReader {
 public:
  explicit ByteReader(std::string_view in) : m_in(in) {}

  std::uint8_t u8();
  std::uint32_t u32();
  std::uint64_t u64();
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  std::int64_t i64() { return static_cast<std::int64_t>(u64()); }
  double f64();
  std::string str();

  /// Marks the input malformed (a value out of range).
  void fail() { m_failed = true; }
  bool ok() const { return !m_failed; }
  std::size_t remaining() const { return m_in.size() - m_pos; }
  bool at_end() const { return m_pos == m_in.size(); }

 private:
  bool take(std::size_t n);

  std::string_view m_in;
  std::size_t m_pos = 0;
  bool m_failed = false;
};

/// FNV-1a, 64 bits. Any one changed byte changes the hash.
std::uint64_t fnv1a64(std::string_view bytes);

}  // namespace adam::core
