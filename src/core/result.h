#pragma once
// A value or the diagnostics that explain why there is none. Warnings may ride along
// with a value.

#include <optional>
#include <utility>

#include "core/diagnostic.h"

namespace adam::core {

template <class T>
class Result {
 public:
  Result(T value) : m_value(std::move(value)) {}  // NOLINT: implicit by design
  Result(Diagnostics diagnostics) : m_diagnostics(std::move(diagnostics)) {}  // NOLINT
  Result(Diagnostic diagnostic) : m_diagnostics{std::move(diagnostic)} {}  // NOLINT

  bool ok() const { return m_value.has_value(); }
  explicit operator bool() const { return ok(); }

  const T& value() const& { return *m_value; }
  T& value() & { return *m_value; }
  T&& value() && { return std::move(*m_value); }
  const T* operator->() const { return &*m_value; }
  T* operator->() { return &*m_value; }
  const T& operator*() const { return *m_value; }
  T& operator*() { return *m_value; }

  const Diagnostics& diagnostics() const { return m_diagnostics; }
  void add(Diagnostic d) { m_diagnostics.push_back(std::move(d)); }

 private:
  std::optional<T> m_value;
  Diagnostics m_diagnostics;
};

}  // namespace adam::core
