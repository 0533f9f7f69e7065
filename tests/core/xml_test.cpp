#include "core/xml.h"

#include <gtest/gtest.h>

namespace adam::core {
namespace {

TEST(Xml, EscapesTheFiveSpecialCharactersAndNothingElse) {
  EXPECT_EQ(escape_xml("a<b & \"c\" 'd'>"), "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;");
  EXPECT_EQ(escape_xml("front_left.hip größe"), "front_left.hip größe");
  EXPECT_EQ(escape_xml(""), "");
}

}  // namespace
}  // namespace adam::core
