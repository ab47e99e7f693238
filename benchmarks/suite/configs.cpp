#include "configs.hpp"

#include <stdexcept>

namespace lookahead::suite {

std::string Config::command_text() const {
  if (kind == Kind::external) return command_template;
  std::string text = "planner solve {domain} {problem}";
  for (const auto& arg : planner_args) text += " " + arg;
  return text;
}

const std::vector<Config>& builtin_configs() {
  static const std::vector<Config> configs = [] {
    std::vector<Config> list;
    auto add = [&list](std::string name, std::vector<std::string> args, std::string what) {
      Config c;
      c.name = std::move(name);
      c.kind = Config::Kind::planner;
      c.planner_args = std::move(args);
      c.description = std::move(what);
      list.push_back(std::move(c));
    };
    add("default", {},
        "the planner's default: lama-first with type-based exploration (lazy greedy best-first "
        "with FF and preferred operators for conditional effects and derived predicates)");
    add("lazy-gbf-ff-pref", {"--search", "lazy-gbf", "--heuristic", "ff", "--preferred"},
        "lazy greedy best-first, FF, preferred operators, type-based exploration (the default "
        "before lama-first)");
    add("optimal", {"--search", "astar", "--heuristic", "lmcut"}, "A* with LM-cut (optimal)");
    add("lama-first", {"--alias", "lama-first"},
        "LAMA's first iteration: lazy greedy search alternating FF and the landmark count");
    add("lama", {"--alias", "lama"},
        "lama-first, then restarting weighted A* bounded by the best cost (anytime)");
    add("bfs-blind", {"--search", "bfs"}, "breadth-first search");
    const std::vector<std::string> searches = {"astar", "gbf", "lazy-gbf", "wastar", "ehc"};
    const std::vector<std::string> heuristics = {"blind", "goalcount", "hmax",
                                                 "hadd",  "ff",        "lmcut"};
    for (const auto& search : searches) {
      for (const auto& heuristic : heuristics) {
        add(search + "-" + heuristic, {"--search", search, "--heuristic", heuristic},
            search + " with " + heuristic);
      }
    }
    return list;
  }();
  return configs;
}

std::optional<Config> find_builtin_config(const std::string& name) {
  for (const auto& c : builtin_configs()) {
    if (c.name == name) return c;
  }
  return std::nullopt;
}

std::string shell_quote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) {
    if (c == '\'') {
      quoted += "'\\''";
    } else {
      quoted += c;
    }
  }
  return quoted + "'";
}

std::string expand_template(const std::string& text,
                            const std::map<std::string, std::string>& values) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '{') {
      out += text[i];
      continue;
    }
    std::size_t close = text.find('}', i);
    if (close == std::string::npos) {
      throw std::invalid_argument("unclosed '{' in command template: " + text);
    }
    std::string key = text.substr(i + 1, close - i - 1);
    auto it = values.find(key);
    if (it == values.end()) {
      throw std::invalid_argument("unknown placeholder {" + key + "} in command template: " +
                                  text);
    }
    out += shell_quote(it->second);
    i = close;
  }
  return out;
}

}  // namespace lookahead::suite
