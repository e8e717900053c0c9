#include <sstream>
#include <string>
#include <vector>

#include "stack/stack.hpp"

// CppUTest last: its leak detector redefines new, which the standard headers use.
#include <CppUTest/TestHarness.h>

namespace {

using rovernav::stack::Analysis;
using rovernav::stack::CallGraph;
using rovernav::stack::Config;

std::string node(const std::string& title, int bytes, const std::string& kind = "static") {
  return "node: { title: \"" + title + "\" label: \"void " + title + "()\\na.cpp:1:1\\n" +
         std::to_string(bytes) + " bytes (" + kind + ")\" }\n";
}
std::string extern_node(const std::string& title) {
  return "node: { title: \"" + title + "\" label: \"" + title +
         "\\n<built-in>\" shape : ellipse }\n";
}
std::string edge(const std::string& from, const std::string& to) {
  return "edge: { sourcename: \"" + from + "\" targetname: \"" + to + "\" label: \"a.cpp:9:3\" }\n";
}
std::string graph(const std::string& body) {
  return "graph: { title: \"a.cpp\"\n" + body + "}\n";
}

const char* const kConfig =
    "background Reset_Handler 16384\n"
    "isr SysTick_Handler 0 2048\n"
    "exception_frame 108\n"
    "library memcpy 0\n";

struct Fixture {
  CallGraph graph;
  Config config;
  Analysis analysis;
};

Fixture analyse(const std::vector<std::string>& cis, const std::string& extra_config = "") {
  Fixture f;
  std::string error;
  for (std::size_t i = 0; i < cis.size(); ++i) {
    const bool ok = f.graph.add_ci("t" + std::to_string(i) + ".ci", cis[i], &error);
    CHECK_TEXT(ok, error.c_str());
  }
  CHECK_TEXT(rovernav::stack::parse_config("stack.cfg", kConfig + extra_config, &f.config, &error),
             error.c_str());
  CHECK(rovernav::stack::check_config("stack.cfg", f.config, &error));
  f.analysis = rovernav::stack::analyse(f.graph, f.config);
  return f;
}

bool has_error(const Analysis& a, const std::string& part) {
  for (const std::string& e : a.errors) {
    if (e.find(part) != std::string::npos) {
      return true;
    }
  }
  return false;
}

std::string errors(const Analysis& a) {
  std::string all;
  for (const std::string& e : a.errors) {
    all += e + "\n";
  }
  return all;
}

const std::string kIsr = node("SysTick_Handler", 8);

}  // namespace

TEST_GROUP(StackTool){};

TEST(StackTool, DeepestPathIsTheLargestSumMergedAcrossUnits) {
  // main calls a (16) and b (8); b calls c (100) from another unit: main > b > c is deepest.
  const std::string one =
      graph(node("Reset_Handler", 8) + edge("Reset_Handler", "main") + node("main", 32) +
            edge("main", "a") + edge("main", "b") + node("a", 16) + edge("a", "memcpy") +
            extern_node("memcpy") + node("b", 8) + extern_node("c") + edge("b", "c") + kIsr);
  const std::string two = graph(node("c", 100) + node("b", 4));
  const Fixture f = analyse({one, two});
  CHECK_TEXT(f.analysis.errors.empty(), errors(f.analysis).c_str());
  LONGS_EQUAL(2, f.analysis.contexts.size());
  const auto& bg = f.analysis.contexts[0];
  LONGS_EQUAL(8 + 32 + 8 + 100, bg.bytes);
  LONGS_EQUAL(4, bg.path.size());
  STRCMP_EQUAL("c", bg.path[3].title.c_str());
  LONGS_EQUAL(8 + 108, f.analysis.contexts[1].bytes);
  LONGS_EQUAL(148 + 116, f.analysis.nested);
}

TEST(StackTool, LocalFunctionsOfTwoUnitsStayApart) {
  const std::string one = graph(node("Reset_Handler", 8) + edge("Reset_Handler", "a.cpp:f") +
                                node("a.cpp:f", 40) + kIsr);
  const std::string two = graph(node("b.cpp:f", 400));
  const Fixture f = analyse({one, two});
  CHECK_TEXT(f.analysis.errors.empty(), errors(f.analysis).c_str());
  LONGS_EQUAL(48, f.analysis.contexts[0].bytes);
}

TEST(StackTool, RecursionIsAnErrorNamingTheCycle) {
  const Fixture f =
      analyse({graph(node("Reset_Handler", 8) + edge("Reset_Handler", "ping") + node("ping", 16) +
                     edge("ping", "pong") + node("pong", 16) + edge("pong", "ping") + kIsr)});
  CHECK(has_error(f.analysis, "recursion"));
  CHECK(has_error(f.analysis, "ping -> pong -> ping"));
}

TEST(StackTool, UnresolvedIndirectCallIsAnError) {
  const Fixture f =
      analyse({graph(node("Reset_Handler", 8) + edge("Reset_Handler", "__indirect_call") +
                     extern_node("__indirect_call") + kIsr)});
  CHECK(has_error(f.analysis, "Reset_Handler (a.cpp:9:3): indirect call not bounded"));
}

TEST(StackTool, IndirectCallResolvedFromTheConfig) {
  const std::string body = node("Reset_Handler", 8) + edge("Reset_Handler", "__indirect_call") +
                           extern_node("__indirect_call") + node("init_one", 24) +
                           node("init_two", 64) + kIsr;
  const Fixture f = analyse({graph(body)}, "indirect Reset_Handler init_*\n");
  CHECK_TEXT(f.analysis.errors.empty(), errors(f.analysis).c_str());
  LONGS_EQUAL(72, f.analysis.contexts[0].bytes);
  // A callee the image lacks is a config error, not silently ignored.
  const Fixture g = analyse({graph(body)}, "indirect Reset_Handler init_one missing\n");
  CHECK(
      has_error(g.analysis, "stack.cfg:5: no function of the image matches the callee 'missing'"));
}

TEST(StackTool, DynamicFrameIsAnError) {
  const Fixture f = analyse({graph(node("Reset_Handler", 8) + edge("Reset_Handler", "vla") +
                                   node("vla", 32, "dynamic") + kIsr)});
  CHECK(has_error(f.analysis, "vla"));
  CHECK(has_error(f.analysis, "dynamic stack frame"));
}

TEST(StackTool, CalleeWithoutGraphOrBoundIsAnError) {
  const Fixture f = analyse({graph(node("Reset_Handler", 8) + edge("Reset_Handler", "sqrt") +
                                   extern_node("sqrt") + kIsr)});
  CHECK(has_error(f.analysis, "calls sqrt, which has no call graph and no 'library' bound"));
}

TEST(StackTool, OverBudgetIsAnError) {
  const Fixture f = analyse({graph(node("Reset_Handler", 8) + node("SysTick_Handler", 2000))});
  CHECK(has_error(f.analysis, "ISR context SysTick_Handler: 2108 bytes, over its budget of 2048"));
}

TEST(StackTool, MalformedInputNamesFileAndLine) {
  CallGraph g;
  std::string error;
  CHECK_FALSE(
      g.add_ci("x.ci", "graph: { title: \"x\"\nnode: { title: \"f\" label: \"f\" }\n}\n", &error));
  STRCMP_CONTAINS("x.ci:2: node 'f' has no 'N bytes", error.c_str());
  Config c;
  CHECK_FALSE(
      rovernav::stack::parse_config("s.cfg", "exception_frame 8\nisr f 0 4096\n", &c, &error));
  STRCMP_CONTAINS("s.cfg:2: ISR budget '4096'", error.c_str());
}

TEST(StackTool, HelpSucceedsAndBadUsageFails) {
  std::ostringstream out;
  std::ostringstream err;
  const char* help[] = {"rovernav-stack", "--help"};
  LONGS_EQUAL(0, rovernav::stack::run(2, help, out, err));
  STRCMP_CONTAINS("--config FILE", out.str().c_str());
  const char* bad[] = {"rovernav-stack", "--bogus"};
  LONGS_EQUAL(2, rovernav::stack::run(2, bad, out, err));
}
