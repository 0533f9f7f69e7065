// What the renderer says when it cannot work: broken or missing shaders (with the GL
// info log), no context, bad sizes.

#include <gtest/gtest.h>

#include "render/detail/context.h"
#include "render/detail/program.h"
#include "render/renderer.h"

namespace adam::render {
namespace {

RendererDef small() {
  RendererDef def;
  def.width = 64;
  def.height = 48;
  return def;
}

std::string messages(const core::Diagnostics& d) { return core::format_all(d); }

TEST(RendererErrors, ABrokenShaderGivesTheFileAndTheCompilerLog) {
  ShaderSources shaders = builtin_shaders();
  shaders["scene.frag"] = "#version 330 core\nout vec4 o_colour;\nvoid main() { o_colour = vec4(undeclared_thing); }\n";
  auto r = Renderer::create(small(), shaders);
  ASSERT_FALSE(r.ok());
  const std::string text = messages(r.diagnostics());
  EXPECT_NE(text.find("scene.frag: error: shader does not compile"), std::string::npos) << text;
  EXPECT_NE(text.find("undeclared_thing"), std::string::npos) << "the GL info log is included: " << text;
  // the log's line numbers are those of the file: line 3 of string 0
  EXPECT_NE(text.find("0:3("), std::string::npos) << text;
}

TEST(RendererErrors, AnErrorInTheLightingPreludeIsPlacedThere) {
  ShaderSources shaders = builtin_shaders();
  shaders["lighting.glsl"] = "// first line\nfloat broken( {\n";
  auto r = Renderer::create(small(), shaders);
  ASSERT_FALSE(r.ok());
  const std::string text = messages(r.diagnostics());
  EXPECT_NE(text.find("1:2("), std::string::npos) << "string 1 is lighting.glsl: " << text;
}

TEST(RendererErrors, ShadersThatDoNotLinkSaySo) {
  ShaderSources shaders = builtin_shaders();
  // compiles, but the program has no main in its vertex stage
  shaders["sky.vert"] = "#version 330 core\nvoid helper() {}\n";
  auto r = Renderer::create(small(), shaders);
  ASSERT_FALSE(r.ok());
  const std::string text = messages(r.diagnostics());
  EXPECT_NE(text.find("sky.vert + sky.frag: error: shaders do not link"), std::string::npos) << text;
}

TEST(RendererErrors, AMissingShaderIsNamed) {
  ShaderSources shaders = builtin_shaders();
  shaders.erase("ground.vert");
  auto r = Renderer::create(small(), shaders);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(messages(r.diagnostics()).find("ground.vert: error: shader is missing"), std::string::npos)
      << messages(r.diagnostics());
}

TEST(RendererErrors, AShaderWithoutVersionLineIsRefused) {
  ShaderSources shaders = builtin_shaders();
  shaders["shadow.frag"] = "void main() {}\n";
  auto r = Renderer::create(small(), shaders);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(messages(r.diagnostics()).find("shadow.frag: error: shader must start with a #version line"),
            std::string::npos);
}

TEST(RendererErrors, AllBrokenShadersAreReportedAtOnce) {
  ShaderSources shaders = builtin_shaders();
  shaders["scene.frag"] = "#version 330 core\nsyntax error here\n";
  shaders["ground.frag"] = "#version 330 core\nsyntax error here\n";
  auto r = Renderer::create(small(), shaders);
  ASSERT_FALSE(r.ok());
  const std::string text = messages(r.diagnostics());
  EXPECT_NE(text.find("scene.frag"), std::string::npos);
  EXPECT_NE(text.find("ground.frag"), std::string::npos);
}

TEST(RendererErrors, NoContextIsAClearError) {
  // OSMesa offers 4.5 at most
  auto c = detail::Context::create(9, 9, 64, 48);
  ASSERT_FALSE(c.ok());
  EXPECT_NE(messages(c.diagnostics()).find("cannot create an OpenGL 9.9 core-profile context with OSMesa"),
            std::string::npos)
      << messages(c.diagnostics());
}

TEST(RendererErrors, BadSettingsAreRefused) {
  RendererDef def = small();
  def.width = 8;
  EXPECT_NE(messages(Renderer::create(def, builtin_shaders()).diagnostics()).find("image size 8x48 outside"),
            std::string::npos);
  def = small();
  def.samples = 3;
  EXPECT_NE(messages(Renderer::create(def, builtin_shaders()).diagnostics()).find("multisampling 3"),
            std::string::npos);
  def = small();
  def.shadow_map_size = 10;
  EXPECT_FALSE(Renderer::create(def, builtin_shaders()).ok());
}

TEST(ShaderText, FragmentShadersGetTheLightingPreludeAfterTheirVersionLine) {
  ShaderSources s = {{"a.frag", "#version 330 core\nBODY\n"}, {"lighting.glsl", "PRELUDE"}, {"a.vert", "#version 330 core\nV\n"}};
  EXPECT_EQ(detail::shader_text(s, "a.frag").value(), "#version 330 core\n#line 1 1\nPRELUDE\n#line 2 0\nBODY\n");
  EXPECT_EQ(detail::shader_text(s, "a.vert").value(), "#version 330 core\nV\n");
}

TEST(ShaderText, TheBuiltInSetHoldsEveryRequiredFile) {
  for (const auto& name : required_shader_names()) EXPECT_TRUE(builtin_shaders().count(name)) << name;
  EXPECT_EQ(builtin_shaders().size(), required_shader_names().size());
}

}  // namespace
}  // namespace adam::render
