// ODE's warnings reach the project's diagnostics, not stderr: the handler that
// ensure_ode_initialized installs records them in the innermost live capture.

#include <gtest/gtest.h>
#include <ode/ode.h>

#include "sim/detail/ode_setup.h"

namespace adam::sim::detail {
namespace {

TEST(OdeMessages, GoToTheInnermostCaptureOfTheThread) {
  ensure_ode_initialized();
  dMessage(1, "outside any capture %d", 0);  // dropped, and no crash
  MessageCapture outer;
  dMessage(3, "LCP internal error, s <= 0 (s=%.4e)", -1.0);
  {
    MessageCapture inner;
    dMessage(4, "inner %s", "one");
    EXPECT_EQ(inner.count(), 1);
    ASSERT_EQ(inner.messages().size(), 1u);
    EXPECT_EQ(inner.messages()[0], "ODE message 4: inner one");
  }
  ASSERT_EQ(outer.count(), 1);
  EXPECT_EQ(outer.messages()[0], "ODE message 3: LCP internal error, s <= 0 (s=-1.0000e+00)");
}

TEST(OdeMessages, KeepTheFirstFewAndCountThemAll) {
  ensure_ode_initialized();
  MessageCapture capture;
  for (int i = 0; i < 100; ++i) dMessage(2, "message %d", i);
  EXPECT_EQ(capture.count(), 100);
  ASSERT_EQ(capture.messages().size(), 8u);
  EXPECT_EQ(capture.messages()[0], "ODE message 2: message 0");
  EXPECT_EQ(capture.messages()[7], "ODE message 2: message 7");
}

}  // namespace
}  // namespace adam::sim::detail
