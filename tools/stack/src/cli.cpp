#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "stack/stack.hpp"

namespace rovernav::stack {

namespace {

constexpr const char* kProgram = "rovernav-stack";

void print_help(std::ostream& out) {
  out << "usage: " << kProgram
      << " --config FILE [--config FILE ...] (--objects LIST | CI_FILE ...)\n"
         "       [--elf IMAGE] [--report FILE]\n"
         "\n"
         "Worst-case stack of each context of a bare-metal image (the background path from the\n"
         "reset handler, each exception handler) from the call graphs GCC writes with\n"
         "-fstack-usage -fcallgraph-info=su: for each context, the largest sum of frame sizes\n"
         "over the call paths from its root, checked against the context's budget.\n"
         "\n"
         "It fails on recursion, on a dynamic frame without a bound, on an indirect call the\n"
         "config does not resolve and on a callee with neither a call graph nor a stated bound.\n"
         "\n"
         "Options\n"
         "  --config FILE   stack settings, one per line ('#' comments); several files add up:\n"
         "                    background FUNCTION BUDGET     the reset path (budget <= "
      << kMaxBackgroundBudget
      << ")\n"
         "                    isr FUNCTION PRIORITY BUDGET   an exception handler (budget <= "
      << kMaxIsrBudget
      << ",\n"
         "                                                   the entry frame included)\n"
         "                    exception_frame BYTES          what the core pushes on entry\n"
         "                    library SYMBOL BYTES           a library function's worst case\n"
         "                                                   with its own callees\n"
         "                    indirect CALLER CALLEE...      the possible targets of CALLER's\n"
         "                                                   indirect calls ('none': none here)\n"
         "                  FUNCTION, CALLER and CALLEE are shell patterns on the symbol, the\n"
         "                  demangled name or the demangled name without its parameters;\n"
         "                  a name with spaces is double-quoted\n"
         "  --objects LIST  a file listing the image's object files, one per line; each\n"
         "                  X.obj (or X.o) is read as its call graph X.ci beside it\n"
         "  CI_FILE         a call graph (.ci) to read, in addition to the list\n"
         "  --elf IMAGE     the linked image: every vector-table handler must be a configured\n"
         "                  context, and the background plus the deepest handler of each\n"
         "                  priority level must fit the linked stack (__stack_limit..__stack_top)\n"
         "  --report FILE   write the report there too, only when every check passes\n"
         "  -h, --help      this text\n"
         "\n"
         "Exit status: 0 within budget; 1 over a budget or not boundable (the report and the\n"
         "reasons are printed); 2 bad command line; 3 an input unreadable or malformed (the\n"
         "message names file and line).\n";
}

bool read_whole(const std::string& path, std::string* contents, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = path + ": cannot open";
    return false;
  }
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) {
    *error = path + ": read error";
    return false;
  }
  *contents = s.str();
  return true;
}

// X.obj -> X.ci (CMake), X.o -> X.ci; a .ci path stays.
std::string ci_of(const std::string& object) {
  const std::size_t slash = object.rfind('/');
  const std::size_t dot = object.rfind('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) {
    return object + ".ci";
  }
  if (object.compare(dot, std::string::npos, ".ci") == 0) {
    return object;
  }
  return object.substr(0, dot) + ".ci";
}

std::string context_name(const ContextResult& c) {
  return c.root->background ? "background" : "isr";
}

}  // namespace

void check_image(const ElfImage& image, const CallGraph& graph, const Config& config,
                 Analysis* analysis) {
  (void)graph;
  for (std::size_t i = 0; i < image.vectors.size(); ++i) {
    const std::string& handler = image.vectors[i];
    bool covered = false;
    bool is_background = false;
    for (const ContextResult& c : analysis->contexts) {
      if (symbol_of(c.title) == handler) {
        covered = true;
        is_background = c.root->background;
      }
    }
    if (!covered) {
      analysis->errors.push_back("vector table entry " + std::to_string(i + 1) + ": handler " +
                                 demangled(handler) + " is no context of the config");
    } else if (i == 0 && !is_background) {
      analysis->errors.push_back("vector table: the reset handler " + demangled(handler) +
                                 " is not the background context");
    }
  }
  (void)config;
  if (!image.stack_bytes) {
    analysis->errors.push_back("the image defines no __stack_limit and __stack_top");
  } else if (analysis->nested > static_cast<std::int64_t>(*image.stack_bytes)) {
    analysis->errors.push_back(
        "background plus nested handlers need " + std::to_string(analysis->nested) +
        " bytes, over the linked stack of " + std::to_string(*image.stack_bytes));
  }
}

void print_report(const Analysis& analysis, const ElfImage* image, std::ostream& out) {
  for (const ContextResult& c : analysis.contexts) {
    out << context_name(c) << " " << demangled(c.title);
    if (!c.root->background) {
      out << " (priority " << c.root->priority << ")";
    }
    out << ": " << c.bytes << " bytes, budget " << c.root->budget << "\n";
    for (const Step& s : c.path) {
      out << "  " << std::setw(6) << s.frame << "  " << demangled(s.title)
          << (s.library ? "  [library bound]" : "") << "\n";
    }
    if (!c.root->background) {
      out << "  (plus the exception entry frame)\n";
    }
    out << "STACK_CONTEXT kind=" << context_name(c) << " root=" << symbol_of(c.title)
        << " bytes=" << c.bytes << " budget=" << c.root->budget << "\n";
  }
  out << "nested: background plus the deepest handler of each priority level: " << analysis.nested
      << " bytes";
  if (image != nullptr && image->stack_bytes) {
    out << " of the linked stack of " << *image->stack_bytes;
  }
  out << "\nSTACK_NESTED bytes=" << analysis.nested;
  if (image != nullptr && image->stack_bytes) {
    out << " size=" << *image->stack_bytes;
  }
  out << "\n";
}

int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  std::vector<std::string> configs;
  std::vector<std::string> ci_files;
  std::string objects;
  std::string elf;
  std::string report;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "-h" || arg == "--help") {
      print_help(out);
      return 0;
    }
    if (arg == "--config" || arg == "--objects" || arg == "--elf" || arg == "--report") {
      if (i + 1 >= argc) {
        err << kProgram << ": " << arg << " needs a value (see --help)\n";
        return 2;
      }
      const std::string value = argv[++i];
      if (arg == "--config") {
        configs.push_back(value);
      } else if (arg == "--objects") {
        objects = value;
      } else if (arg == "--elf") {
        elf = value;
      } else {
        report = value;
      }
      continue;
    }
    if (!arg.empty() && arg[0] == '-') {
      err << kProgram << ": unknown option '" << arg << "' (see --help)\n";
      return 2;
    }
    ci_files.push_back(arg);
  }
  if (configs.empty()) {
    err << kProgram << ": --config is required (see --help)\n";
    return 2;
  }
  if (objects.empty() && ci_files.empty()) {
    err << kProgram << ": no call graphs: give --objects or .ci files (see --help)\n";
    return 2;
  }
  std::string error;
  std::string text;
  Config config;
  for (const std::string& path : configs) {
    if (!read_whole(path, &text, &error) || !parse_config(path, text, &config, &error)) {
      err << kProgram << ": " << error << "\n";
      return 3;
    }
  }
  if (!check_config(configs.back(), config, &error)) {
    err << kProgram << ": " << error << "\n";
    return 3;
  }
  if (!objects.empty()) {
    if (!read_whole(objects, &text, &error)) {
      err << kProgram << ": " << error << "\n";
      return 3;
    }
    std::istringstream list(text);
    std::string line;
    int n = 0;
    while (std::getline(list, line)) {
      ++n;
      if (line.empty()) {
        continue;
      }
      const std::string ci = ci_of(line);
      std::ifstream probe(ci);
      if (!probe) {
        err << kProgram << ": " << objects << ":" << n << ": no call graph " << ci
            << " for this object (compiled without -fcallgraph-info=su?)\n";
        return 3;
      }
      ci_files.push_back(ci);
    }
  }
  CallGraph graph;
  for (const std::string& path : ci_files) {
    if (!read_whole(path, &text, &error) || !graph.add_ci(path, text, &error)) {
      err << kProgram << ": " << error << "\n";
      return 3;
    }
  }
  ElfImage image;
  if (!elf.empty() && (!read_whole(elf, &text, &error) || !read_elf(elf, text, &image, &error))) {
    err << kProgram << ": " << error << "\n";
    return 3;
  }
  Analysis analysis = analyse(graph, config, elf.empty() ? nullptr : &image);
  if (!elf.empty()) {
    check_image(image, graph, config, &analysis);
  }
  std::ostringstream printed;
  print_report(analysis, elf.empty() ? nullptr : &image, printed);
  out << printed.str();
  if (!analysis.errors.empty()) {
    for (const std::string& e : analysis.errors) {
      err << kProgram << ": " << e << "\n";
    }
    if (!report.empty()) {
      std::remove(report.c_str());
    }
    return 1;
  }
  if (!report.empty()) {
    const std::string tmp = report + ".tmp";
    {
      std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
      f << printed.str();
      if (!f.flush()) {
        err << kProgram << ": " << tmp << ": cannot write the report\n";
        std::remove(tmp.c_str());
        return 3;
      }
    }
    if (std::rename(tmp.c_str(), report.c_str()) != 0) {
      err << kProgram << ": " << report << ": cannot write the report\n";
      std::remove(tmp.c_str());
      return 3;
    }
  }
  return 0;
}

}  // namespace rovernav::stack
