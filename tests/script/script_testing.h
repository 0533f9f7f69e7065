#pragma once
// Helpers for the script tests.

#include <gtest/gtest.h>

#include <string>

#include "script/script.h"
#include "support/files.h"

namespace adam::script::testing {

inline Loaded load_ok(const std::string& text) {
  auto r = load(text, "test.adam");
  EXPECT_TRUE(r.ok()) << core::format_all(r.diagnostics());
  if (!r.ok()) return {};
  return std::move(r).value();
}

inline std::string errors_of(const std::string& text) {
  auto r = load(text, "test.adam");
  EXPECT_FALSE(r.ok()) << "expected errors for:\n" << text;
  return core::format_all(r.diagnostics());
}

using adam::testing::read_file;

inline int index_of(const Loaded& l, const std::string& path) {
  for (std::size_t i = 0; i < l.paths.size(); ++i)
    if (l.paths[i] == path) return static_cast<int>(i);
  ADD_FAILURE() << "no module " << path;
  return 0;
}

}  // namespace adam::script::testing
