// Names and paths from input files reach the emitted C only as C string literals or as
// comment text that cannot end the comment, and the network's C name never takes a file or
// include guard of the program: graphs whose names hold quotes, backslashes, comment marks,
// trigraphs, spaces and non-ASCII bytes compile with -Werror and run bit-exact, with every
// name read back unchanged; a name with a control byte is a located error.
#include <gtest/gtest.h>

#include <string>

#include "codegen/c_writer.h"
#include "flow/run.h"
#include "flow/toolchain.h"
#include "front/parse.h"
#include "hostile_graph.h"

namespace at {
namespace {

Graph parse(const std::string& text) {
  Graph g;
  std::string err;
  EXPECT_TRUE(parse_graph_text(text, "names.yaml", &g, &err)) << err;
  return g;
}

void run_on(Target target, const std::string& graph_name) {
  std::string why;
  if (!target_available(target, &why)) GTEST_SKIP() << why;
  const Graph g = parse(hostile_graph_text(graph_name));
  RunOptions o;
  o.target = target;
  o.compile.source_name = "x*/\n#error injected \\";
  RunResult r;
  std::string err;
  ASSERT_TRUE(run_graph(g, o, &r, &err)) << err;
  EXPECT_TRUE(r.bit_exact);
  ASSERT_EQ(r.layers.size(), g.nodes.size());
  for (size_t i = 0; i < g.nodes.size(); ++i) EXPECT_EQ(r.layers[i].name, g.nodes[i].name);
  ASSERT_EQ(r.outputs.size(), 2u);
  EXPECT_EQ(r.outputs[0].name, "out put");
  EXPECT_EQ(r.outputs[1].name,
            "x/*y ?"
            "?/");
  for (const GeneratedFile& f : r.compiled.files) {
    if (f.name == "plan.txt") continue;
    EXPECT_EQ(f.text.find("\n#error"), std::string::npos) << f.name;
  }
}

TEST(HostileNames, CompileAndRunOnTheHost) {
  run_on(Target::kHost, "names");
  run_on(Target::kHost, "main");    // the network's files must not replace main.c
  run_on(Target::kHost, "string");  // nor shadow <string.h> on the include path
}

TEST(HostileNames, CompileAndRunOnTheEmulator) {
  run_on(Target::kEmu, "rt_rt");
}

TEST(HostileNames, ControlBytesAreLocatedErrors) {
  Graph g;
  std::string err;
  EXPECT_FALSE(parse_graph_text(hostile_graph_text("tab\there"), "names.yaml", &g, &err));
  EXPECT_EQ(
      err.rfind("names.yaml:1:7: error: 'name' must not contain control characters (byte 9)", 0),
      0u)
      << err;
}

TEST(HostileNames, Escapes) {
  EXPECT_EQ(c_string("a\"b\\c?d\n\x7f"), "\"a\\\"b\\\\c\\?d\\012\\177\"");
  EXPECT_EQ(c_string("\xc3\xbc"), "\"\\303\\274\"");
  EXPECT_EQ(comment_text("x*/y/*z\n"), "x*\\/y/\\*z\\012");
}

}  // namespace
}  // namespace at
