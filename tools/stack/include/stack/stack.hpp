#pragma once
// Worst-case stack of each context of a bare-metal image, from GCC's -fcallgraph-info=su call
// graphs (.ci files, VCG), a board's stack configuration and, optionally, the linked ELF.
#include <cstdint>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace rovernav::stack {

//! A call from a function: to a named function, or indirect (target "__indirect_call").
struct Call {
  std::string target;  //!< node title; kIndirect for an indirect call
  std::string site;    //!< "file:line:column" of the call, when GCC gives it
};

inline constexpr const char* kIndirect = "__indirect_call";

//! A function of the merged call graph, keyed by its .ci title (the assembler name, prefixed
//! with "file:" for a function local to its translation unit).
struct Function {
  std::string title;
  std::string where;        //!< "file:line:column" of the definition
  bool defined = false;     //!< a .ci file gave its frame (not only a declaration)
  std::int64_t frame = 0;   //!< bytes of its own frame (max over the definitions merged)
  bool dynamic = false;     //!< its frame size is dynamic and unbounded
  std::vector<Call> calls;  //!< union over the definitions merged
};

//! The functions of every .ci file of an image, merged across translation units by title.
class CallGraph {
 public:
  //! Adds the graph of one .ci file; false with *error = "<path>:<line>: <problem>".
  bool add_ci(const std::string& path, const std::string& text, std::string* error);
  const std::map<std::string, Function>& functions() const { return functions_; }
  const Function* find(const std::string& title) const;

 private:
  std::map<std::string, Function> functions_;
};

//! The mangled name of a title (without the "file:" prefix of a local function).
std::string symbol_of(const std::string& title);
//! The demangled name of a title (the symbol itself when it is not a C++ name).
std::string demangled(const std::string& title);
//! True when a config pattern (shell wildcards) names the function: its symbol, its demangled
//! name, or its demangled name without the parameter list.
bool pattern_matches(const std::string& pattern, const std::string& title);

//! A context: the background path from the reset handler, or an exception handler.
struct Root {
  bool background = false;
  std::string pattern;
  int priority = 0;         //!< exception priority (lower preempts higher); ISRs only
  std::int64_t budget = 0;  //!< bytes, the hardware's entry frame included for an ISR
  int line = 0;
};

//! What an indirect call in a caller may reach.
struct IndirectEntry {
  std::string caller;                //!< pattern
  std::vector<std::string> callees;  //!< patterns; empty: the call reaches nothing here
  std::string file;
  int line = 0;
};

//! A library function without call-graph information: its stated worst case with its callees.
struct LibraryBound {
  std::int64_t bytes = 0;
  std::string file;
  int line = 0;
};

//! Hard ceilings of the budgets a config may set.
inline constexpr std::int64_t kMaxBackgroundBudget = 16 * 1024;
inline constexpr std::int64_t kMaxIsrBudget = 2 * 1024;

struct Config {
  std::vector<Root> roots;
  std::int64_t exception_frame = -1;  //!< bytes the core pushes on exception entry
  std::map<std::string, LibraryBound> libraries;
  std::vector<IndirectEntry> indirect;
};

//! Adds one config file's lines to *config; false with *error = "<path>:<line>: <problem>".
bool parse_config(const std::string& path, const std::string& text, Config* config,
                  std::string* error);
//! Checks a complete config (a background root, the exception frame); false with *error.
bool check_config(const std::string& path, const Config& config, std::string* error);

//! One function of a deepest path and its contribution.
struct Step {
  std::string title;
  std::int64_t frame = 0;
  bool library = false;
};

struct ContextResult {
  const Root* root = nullptr;
  std::string title;       //!< the root's function
  std::int64_t bytes = 0;  //!< worst case, the entry frame included for an ISR
  std::vector<Step> path;  //!< the deepest call chain, root first
};

struct Analysis {
  std::vector<ContextResult> contexts;
  std::vector<std::string> errors;  //!< recursion, dynamic frames, unbounded calls, budgets
  std::int64_t nested = 0;          //!< background plus the deepest ISR of each priority level
};

//! What the tool needs of the linked image.
struct ElfImage {
  std::map<std::string, std::uint32_t> functions;  //!< function symbol -> address (Thumb bit off)
  std::optional<std::uint32_t> stack_bytes;        //!< __stack_top - __stack_limit
  std::vector<std::string> vectors;                //!< handlers of the vector table, entry 1 on
};
//! Worst-case stack of each root; every problem found is in errors. With the image, a callee
//! without a call graph that is an alias of a function with one (a C1 constructor emitted as
//! its C2, say: the same address) is bounded as that function.
Analysis analyse(const CallGraph& graph, const Config& config, const ElfImage* image = nullptr);

//! Reads an ELF32 little-endian image; false with *error = "<path>: <problem>".
bool read_elf(const std::string& path, const std::string& bytes, ElfImage* image,
              std::string* error);

//! Checks the analysis against the image: every vector handler is a configured root and the
//! nested worst case fits the linked stack. Adds problems to analysis->errors.
void check_image(const ElfImage& image, const CallGraph& graph, const Config& config,
                 Analysis* analysis);

//! The report: one block per context, then the nested total.
void print_report(const Analysis& analysis, const ElfImage* image, std::ostream& out);

//! Runs the command (argv[0] is the program name). 0 within budget, 1 a budget or bound
//! failure, 2 a usage error, 3 unreadable or malformed input.
int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace rovernav::stack
