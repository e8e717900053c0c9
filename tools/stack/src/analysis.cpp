#include <algorithm>
#include <set>

#include "stack/stack.hpp"

namespace rovernav::stack {

namespace {

// A callee the analysis can bound: a function with a frame, or a stated library bound.
struct Target {
  std::string title;
  bool library = false;
};

class Analyser {
 public:
  Analyser(const CallGraph& graph, const Config& config, const ElfImage* image)
      : graph_(graph), config_(config) {
    if (image == nullptr) {
      return;
    }
    std::map<std::string, int> count;
    std::map<std::string, std::string> title_of;
    for (const auto& [title, f] : graph.functions()) {
      if (f.defined) {
        ++count[symbol_of(title)];
        title_of[symbol_of(title)] = title;
      }
    }
    std::map<std::uint32_t, std::vector<std::string>> at;
    for (const auto& [symbol, address] : image->functions) {
      at[address].push_back(symbol);
    }
    for (const auto& [address, symbols] : at) {
      for (const std::string& s : symbols) {
        if (count[s] != 1) {
          continue;
        }
        for (const std::string& alias : symbols) {
          if (alias != s) {
            alias_[alias] = title_of[s];
          }
        }
      }
    }
  }

  void resolve_indirect_entries() {
    for (const IndirectEntry& e : config_.indirect) {
      const std::string at = e.file + ":" + std::to_string(e.line) + ": ";
      std::vector<std::string> callers;
      for (const auto& [title, f] : graph_.functions()) {
        if (f.defined && pattern_matches(e.caller, title)) {
          callers.push_back(title);
        }
      }
      if (callers.empty()) {
        errors_.push_back(at + "no function of the image matches the caller '" + e.caller + "'");
        continue;
      }
      std::vector<Target> targets;
      for (const std::string& pattern : e.callees) {
        bool found = false;
        for (const auto& [title, f] : graph_.functions()) {
          if (f.defined && pattern_matches(pattern, title)) {
            targets.push_back(Target{title, false});
            found = true;
          }
        }
        for (const auto& [name, bound] : config_.libraries) {
          if (pattern_matches(pattern, name)) {
            targets.push_back(Target{name, true});
            found = true;
          }
        }
        if (!found) {
          errors_.push_back(at + "no function of the image matches the callee '" + pattern + "'");
        }
      }
      bool any_indirect = false;
      for (const std::string& caller : callers) {
        const Function& f = *graph_.find(caller);
        if (std::any_of(f.calls.begin(), f.calls.end(),
                        [](const Call& c) { return c.target == kIndirect; })) {
          any_indirect = true;
          auto& list = indirect_[caller];
          list.insert(list.end(), targets.begin(), targets.end());
        }
      }
      if (!any_indirect) {
        errors_.push_back(at + "no function matching '" + e.caller +
                          "' makes an indirect call: stale entry");
      }
    }
  }

  // Worst case of a target in bytes; records the deepest callee for the path.
  std::int64_t worst(const Target& t) {
    if (t.library) {
      return config_.libraries.at(t.title).bytes;
    }
    const auto done = worst_.find(t.title);
    if (done != worst_.end()) {
      return done->second;
    }
    if (on_path_.count(t.title) != 0) {
      report_cycle(t.title);
      return 0;
    }
    const Function& f = *graph_.find(t.title);
    if (f.dynamic) {
      errors_.push_back(demangled(f.title) + " (" + f.where +
                        "): dynamic stack frame (alloca or a variable-length array) without a "
                        "bound");
    }
    on_path_.insert(t.title);
    path_.push_back(t.title);
    std::int64_t deepest = 0;
    Target deepest_target;
    bool has_child = false;
    for (const Call& c : f.calls) {
      for (const Target& callee : targets_of(f, c)) {
        const std::int64_t w = worst(callee);
        if (!has_child || w > deepest) {
          deepest = w;
          deepest_target = callee;
          has_child = true;
        }
      }
    }
    path_.pop_back();
    on_path_.erase(t.title);
    const std::int64_t total = f.frame + deepest;
    worst_[t.title] = total;
    if (has_child) {
      child_[t.title] = deepest_target;
    }
    return total;
  }

  std::vector<Step> deepest_path(const std::string& root) const {
    std::vector<Step> path;
    Target t{root, false};
    for (;;) {
      if (t.library) {
        path.push_back(Step{t.title, config_.libraries.at(t.title).bytes, true});
        return path;
      }
      const Function* f = graph_.find(t.title);
      path.push_back(Step{t.title, f->frame, false});
      const auto next = child_.find(t.title);
      if (next == child_.end() || path.size() > graph_.functions().size()) {
        return path;
      }
      t = next->second;
    }
  }

  std::vector<std::string> take_errors() { return std::move(errors_); }

 private:
  std::vector<Target> targets_of(const Function& f, const Call& c) {
    const std::string site = c.site.empty() ? f.where : c.site;
    if (c.target == kIndirect) {
      const auto it = indirect_.find(f.title);
      if (it == indirect_.end()) {
        note_once("indirect:" + f.title, demangled(f.title) + " (" + site +
                                             "): indirect call not bounded: add an 'indirect' "
                                             "entry naming its possible callees to the config");
        return {};
      }
      return it->second;
    }
    const Function* callee = graph_.find(c.target);
    if (callee != nullptr && callee->defined) {
      return {Target{c.target, false}};
    }
    const std::string symbol = symbol_of(c.target);
    const auto alias = alias_.find(symbol);
    if (alias != alias_.end()) {
      return {Target{alias->second, false}};
    }
    if (config_.libraries.count(symbol) != 0) {
      return {Target{symbol, true}};
    }
    note_once("unknown:" + c.target,
              demangled(f.title) + " (" + site + "): calls " + demangled(c.target) +
                  ", which has no call graph and no 'library' bound in the config");
    return {};
  }

  void note_once(const std::string& key, const std::string& message) {
    if (noted_.insert(key).second) {
      errors_.push_back(message);
    }
  }

  void report_cycle(const std::string& again) {
    const auto from = std::find(path_.begin(), path_.end(), again);
    std::vector<std::string> cycle(from, path_.end());
    std::vector<std::string> sorted = cycle;
    std::sort(sorted.begin(), sorted.end());
    std::string key = "cycle:";
    for (const std::string& s : sorted) {
      key += s + ";";
    }
    std::string text = "recursion, the stack cannot be bounded: ";
    for (const std::string& s : cycle) {
      text += demangled(s) + " -> ";
    }
    text += demangled(again);
    note_once(key, text);
  }

  const CallGraph& graph_;
  const Config& config_;
  std::map<std::string, std::vector<Target>> indirect_;
  std::map<std::string, std::string> alias_;  // symbol -> title of the function at its address
  std::map<std::string, std::int64_t> worst_;
  std::map<std::string, Target> child_;
  std::set<std::string> on_path_;
  std::vector<std::string> path_;
  std::set<std::string> noted_;
  std::vector<std::string> errors_;
};

}  // namespace

Analysis analyse(const CallGraph& graph, const Config& config, const ElfImage* image) {
  Analysis a;
  Analyser analyser(graph, config, image);
  analyser.resolve_indirect_entries();
  std::vector<std::string> problems;
  std::int64_t background = 0;
  std::map<int, std::int64_t> deepest_per_level;
  for (const Root& root : config.roots) {
    std::vector<std::string> titles;
    for (const auto& [title, f] : graph.functions()) {
      if (f.defined && pattern_matches(root.pattern, title)) {
        titles.push_back(title);
      }
    }
    if (titles.size() != 1) {
      problems.push_back("config line " + std::to_string(root.line) + ": '" + root.pattern +
                         "' names " + std::to_string(titles.size()) +
                         " functions of the image, not one");
      continue;
    }
    ContextResult r;
    r.root = &root;
    r.title = titles[0];
    r.bytes =
        analyser.worst(Target{r.title, false}) + (root.background ? 0 : config.exception_frame);
    r.path = analyser.deepest_path(r.title);
    if (r.bytes > root.budget) {
      problems.push_back(std::string(root.background ? "background" : "ISR") + " context " +
                         demangled(r.title) + ": " + std::to_string(r.bytes) +
                         " bytes, over its budget of " + std::to_string(root.budget));
    }
    if (root.background) {
      background = r.bytes;
    } else {
      std::int64_t& level = deepest_per_level[root.priority];
      level = std::max(level, r.bytes);
    }
    a.contexts.push_back(std::move(r));
  }
  a.nested = background;
  for (const auto& [priority, bytes] : deepest_per_level) {
    a.nested += bytes;
  }
  a.errors = analyser.take_errors();
  a.errors.insert(a.errors.end(), problems.begin(), problems.end());
  return a;
}

}  // namespace rovernav::stack
