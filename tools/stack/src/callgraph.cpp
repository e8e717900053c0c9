#include <cxxabi.h>
#include <fnmatch.h>

#include <cstdlib>
#include <memory>
#include <sstream>
#include <utility>

#include "stack/stack.hpp"

namespace rovernav::stack {

namespace {

// One "key: value" list of a VCG line; values are quoted strings (escapes kept undone: the
// label's "\n" separators stay two characters) or bare words.
bool parse_fields(const std::string& line, std::size_t from,
                  std::vector<std::pair<std::string, std::string>>* fields, std::string* problem) {
  std::size_t i = from;
  const auto skip_space = [&] {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) {
      ++i;
    }
  };
  for (;;) {
    skip_space();
    if (i >= line.size()) {
      *problem = "unterminated entry (no closing '}')";
      return false;
    }
    if (line[i] == '}') {
      return true;
    }
    const std::size_t key_start = i;
    while (i < line.size() && line[i] != ':' && line[i] != ' ') {
      ++i;
    }
    std::string key = line.substr(key_start, i - key_start);
    skip_space();
    if (i >= line.size() || line[i] != ':' || key.empty()) {
      *problem = "expected 'key: value'";
      return false;
    }
    ++i;
    skip_space();
    std::string value;
    if (i < line.size() && line[i] == '"') {
      ++i;
      bool closed = false;
      while (i < line.size()) {
        if (line[i] == '\\' && i + 1 < line.size()) {
          value += line[i];
          value += line[i + 1];
          i += 2;
          continue;
        }
        if (line[i] == '"') {
          closed = true;
          ++i;
          break;
        }
        value += line[i++];
      }
      if (!closed) {
        *problem = "unterminated string";
        return false;
      }
    } else {
      const std::size_t v = i;
      while (i < line.size() && line[i] != ' ' && line[i] != '}') {
        ++i;
      }
      value = line.substr(v, i - v);
    }
    fields->emplace_back(std::move(key), std::move(value));
  }
}

std::string field(const std::vector<std::pair<std::string, std::string>>& fields,
                  const std::string& key) {
  for (const auto& [k, v] : fields) {
    if (k == key) {
      return v;
    }
  }
  return {};
}

bool has_field(const std::vector<std::pair<std::string, std::string>>& fields,
               const std::string& key) {
  for (const auto& kv : fields) {
    if (kv.first == key) {
      return true;
    }
  }
  return false;
}

// The label's parts, split at its literal "\n" separators.
std::vector<std::string> label_parts(const std::string& label) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t at = label.find("\\n", start);
    parts.push_back(label.substr(start, at == std::string::npos ? std::string::npos : at - start));
    if (at == std::string::npos) {
      return parts;
    }
    start = at + 2;
  }
}

// "N bytes (static)", "N bytes (dynamic,bounded)" or "N bytes (dynamic)".
bool parse_frame(const std::string& text, std::int64_t* bytes, bool* dynamic) {
  std::istringstream in(text);
  long long n = -1;
  std::string unit;
  std::string qualifier;
  if (!(in >> n >> unit >> qualifier) || n < 0 || unit != "bytes") {
    return false;
  }
  *bytes = n;
  if (qualifier == "(static)" || qualifier == "(dynamic,bounded)") {
    *dynamic = false;
    return true;
  }
  if (qualifier == "(dynamic)") {
    *dynamic = true;
    return true;
  }
  return false;
}

void add_call(Function* f, Call call) {
  for (const Call& c : f->calls) {
    if (c.target == call.target && c.site == call.site) {
      return;
    }
  }
  f->calls.push_back(std::move(call));
}

}  // namespace

bool CallGraph::add_ci(const std::string& path, const std::string& text, std::string* error) {
  std::istringstream in(text);
  std::string line;
  int n = 0;
  bool in_graph = false;
  const auto fail = [&](const std::string& problem) {
    *error = path + ":" + std::to_string(n) + ": " + problem;
    return false;
  };
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') {
      line.pop_back();
    }
    if (line.empty()) {
      continue;
    }
    if (line.rfind("graph: {", 0) == 0) {
      if (in_graph) {
        return fail("a second 'graph:' inside the graph");
      }
      in_graph = true;
      continue;
    }
    if (line == "}") {
      if (!in_graph) {
        return fail("'}' outside a graph");
      }
      in_graph = false;
      continue;
    }
    if (!in_graph) {
      return fail("entry outside 'graph: { ... }'");
    }
    std::vector<std::pair<std::string, std::string>> fields;
    std::string problem;
    if (line.rfind("node: {", 0) == 0) {
      if (!parse_fields(line, 7, &fields, &problem)) {
        return fail("node: " + problem);
      }
      const std::string title = field(fields, "title");
      if (title.empty()) {
        return fail("node without a title");
      }
      Function& f = functions_[title];
      f.title = title;
      const std::vector<std::string> parts = label_parts(field(fields, "label"));
      // A node drawn as an ellipse is a declaration only: a callee defined elsewhere.
      if (has_field(fields, "shape")) {
        continue;
      }
      std::int64_t bytes = 0;
      bool dynamic = false;
      if (parts.size() < 3 || !parse_frame(parts.back(), &bytes, &dynamic)) {
        return fail("node '" + title +
                    "' has no 'N bytes (static|dynamic[,bounded])' in its label (compiled "
                    "without -fcallgraph-info=su?)");
      }
      if (!f.defined) {
        f.where = parts[parts.size() - 2];
      }
      f.defined = true;
      f.frame = std::max(f.frame, bytes);
      f.dynamic = f.dynamic || dynamic;
      continue;
    }
    if (line.rfind("edge: {", 0) == 0) {
      if (!parse_fields(line, 7, &fields, &problem)) {
        return fail("edge: " + problem);
      }
      const std::string source = field(fields, "sourcename");
      const std::string target = field(fields, "targetname");
      if (source.empty() || target.empty()) {
        return fail("edge without sourcename or targetname");
      }
      Function& f = functions_[source];
      f.title = source;
      add_call(&f, Call{target, field(fields, "label")});
      continue;
    }
    return fail("unknown entry '" + line.substr(0, line.find(' ')) + "'");
  }
  if (in_graph) {
    return fail("graph not closed with '}'");
  }
  return true;
}

const Function* CallGraph::find(const std::string& title) const {
  const auto it = functions_.find(title);
  return it == functions_.end() ? nullptr : &it->second;
}

std::string symbol_of(const std::string& title) {
  const std::size_t colon = title.rfind(':');
  return colon == std::string::npos ? title : title.substr(colon + 1);
}

std::string demangled(const std::string& title) {
  const std::string symbol = symbol_of(title);
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> text(
      abi::__cxa_demangle(symbol.c_str(), nullptr, nullptr, &status), std::free);
  return status == 0 && text ? std::string(text.get()) : symbol;
}

namespace {

// The demangled name without its trailing parameter list (and qualifiers after it).
std::string without_parameters(const std::string& name) {
  const std::size_t close = name.rfind(')');
  if (close == std::string::npos) {
    return name;
  }
  int depth = 0;
  for (std::size_t i = close + 1; i-- > 0;) {
    if (name[i] == ')') {
      ++depth;
    } else if (name[i] == '(' && --depth == 0) {
      return name.substr(0, i);
    }
  }
  return name;
}

}  // namespace

bool pattern_matches(const std::string& pattern, const std::string& title) {
  const auto match = [&](const std::string& s) {
    return fnmatch(pattern.c_str(), s.c_str(), FNM_NOESCAPE) == 0;
  };
  const std::string symbol = symbol_of(title);
  if (match(symbol) || match(title)) {
    return true;
  }
  const std::string name = demangled(title);
  return name != symbol && (match(name) || match(without_parameters(name)));
}

}  // namespace rovernav::stack
