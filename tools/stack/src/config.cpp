#include <cerrno>
#include <cstdlib>
#include <sstream>

#include "stack/stack.hpp"

namespace rovernav::stack {

namespace {

// Splits a config line into words; a word may be double-quoted to hold spaces; '#' starts a
// comment outside quotes.
bool split_words(const std::string& line, std::vector<std::string>* words, std::string* problem) {
  std::size_t i = 0;
  while (i < line.size()) {
    if (line[i] == ' ' || line[i] == '\t' || line[i] == '\r') {
      ++i;
      continue;
    }
    if (line[i] == '#') {
      return true;
    }
    std::string word;
    if (line[i] == '"') {
      const std::size_t close = line.find('"', i + 1);
      if (close == std::string::npos) {
        *problem = "unterminated quoted name";
        return false;
      }
      word = line.substr(i + 1, close - i - 1);
      i = close + 1;
    } else {
      while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') {
        word += line[i++];
      }
    }
    words->push_back(word);
  }
  return true;
}

bool parse_integer(const std::string& text, long long lo, long long hi, long long* out) {
  if (text.empty()) {
    return false;
  }
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (*end != '\0' || errno == ERANGE || v < lo || v > hi) {
    return false;
  }
  *out = v;
  return true;
}

}  // namespace

bool parse_config(const std::string& path, const std::string& text, Config* config,
                  std::string* error) {
  std::istringstream in(text);
  std::string line;
  int n = 0;
  const auto fail = [&](const std::string& problem) {
    *error = path + ":" + std::to_string(n) + ": " + problem;
    return false;
  };
  while (std::getline(in, line)) {
    ++n;
    std::vector<std::string> w;
    std::string problem;
    if (!split_words(line, &w, &problem)) {
      return fail(problem);
    }
    if (w.empty()) {
      continue;
    }
    const std::string& key = w[0];
    long long v = 0;
    if (key == "background") {
      if (w.size() != 3) {
        return fail("expected 'background <function> <budget bytes>'");
      }
      if (!parse_integer(w[2], 1, kMaxBackgroundBudget, &v)) {
        return fail("background budget '" + w[2] + "' is not a number of bytes in 1.." +
                    std::to_string(kMaxBackgroundBudget));
      }
      for (const Root& r : config->roots) {
        if (r.background) {
          return fail("a second background context (the first is on line " +
                      std::to_string(r.line) + ")");
        }
      }
      config->roots.push_back(Root{true, w[1], 0, v, n});
    } else if (key == "isr") {
      long long priority = 0;
      if (w.size() != 4) {
        return fail("expected 'isr <function> <priority> <budget bytes>'");
      }
      if (!parse_integer(w[2], -3, 255, &priority)) {
        return fail("priority '" + w[2] + "' is not an integer in -3..255");
      }
      if (!parse_integer(w[3], 1, kMaxIsrBudget, &v)) {
        return fail("ISR budget '" + w[3] + "' is not a number of bytes in 1.." +
                    std::to_string(kMaxIsrBudget));
      }
      config->roots.push_back(Root{false, w[1], static_cast<int>(priority), v, n});
    } else if (key == "exception_frame") {
      if (w.size() != 2 || !parse_integer(w[1], 0, 4096, &v)) {
        return fail("expected 'exception_frame <bytes>' with bytes in 0..4096");
      }
      config->exception_frame = v;
    } else if (key == "library") {
      if (w.size() != 3 || !parse_integer(w[2], 0, 1 << 20, &v)) {
        return fail("expected 'library <symbol> <bytes>'");
      }
      if (config->libraries.count(w[1]) != 0) {
        const LibraryBound& old = config->libraries[w[1]];
        return fail("library '" + w[1] + "' already bounded at " + old.file + ":" +
                    std::to_string(old.line));
      }
      config->libraries[w[1]] = LibraryBound{v, path, n};
    } else if (key == "indirect") {
      if (w.size() < 3) {
        return fail("expected 'indirect <caller> <callee>...' or 'indirect <caller> none'");
      }
      IndirectEntry e{w[1], {}, path, n};
      if (!(w.size() == 3 && w[2] == "none")) {
        e.callees.assign(w.begin() + 2, w.end());
      }
      config->indirect.push_back(std::move(e));
    } else {
      return fail("unknown setting '" + key +
                  "' (background, isr, exception_frame, library, indirect)");
    }
  }
  return true;
}

bool check_config(const std::string& path, const Config& config, std::string* error) {
  bool background = false;
  for (const Root& r : config.roots) {
    background = background || r.background;
  }
  if (!background) {
    *error = path + ": no 'background <function> <budget>' context";
    return false;
  }
  if (config.exception_frame < 0) {
    *error = path + ": no 'exception_frame <bytes>' (the core's stacking on exception entry)";
    return false;
  }
  return true;
}

}  // namespace rovernav::stack
