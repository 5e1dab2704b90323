#include "planner/gui/script.h"

#include <fstream>
#include <sstream>

namespace liftplan {
namespace {

struct Verb {
  const char* name;
  int args;  // -1: the rest of the line, as one argument
};
constexpr Verb kVerbs[] = {{"frames", 1}, {"slider", 2},   {"click", -1},  {"mouse", 2},
                           {"down", 0},   {"up", 0},       {"drag", 2},    {"wheel", 1},
                           {"name", -1},  {"preset", 1},   {"capture", 1}, {"snapshot", 1},
                           {"save", 1},   {"dump", 1},     {"quit", 0},    {"play", 1},
                           {"pause", 0},  {"advance", -1}, {"speed", 1},   {"restart", 0}};

}  // namespace

bool ReadScript(const std::string& path, std::vector<ScriptAction>& actions, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = path + ": error: cannot read the script";
    return false;
  }
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) {
    const size_t hash = text.find('#');
    if (hash != std::string::npos) text.erase(hash);
    const size_t start = text.find_first_not_of(" \t");
    if (start == std::string::npos) continue;
    const auto fail = [&](size_t column, const std::string& what) {
      error =
          path + ":" + std::to_string(line) + ":" + std::to_string(column + 1) + ": error: " + what;
      return false;
    };
    std::istringstream words(text.substr(start));
    ScriptAction a;
    a.line = line;
    words >> a.verb;
    const Verb* verb = nullptr;
    for (const Verb& v : kVerbs) {
      if (a.verb == v.name) verb = &v;
    }
    if (verb == nullptr) {
      return fail(start,
                  "expected an action (frames, slider, click, mouse, down, up, drag, "
                  "wheel, name, preset, capture, snapshot, save, dump, quit, play, pause, advance, "
                  "speed, restart), found '" +
                      a.verb + "'");
    }
    const size_t after = start + a.verb.size();
    if (verb->args < 0) {
      const size_t rest = text.find_first_not_of(" \t", after);
      if (rest == std::string::npos) return fail(after, "expected text after '" + a.verb + "'");
      const size_t end = text.find_last_not_of(" \t\r");
      a.args.push_back(text.substr(rest, end + 1 - rest));
    } else if (a.verb == "slider") {
      std::string name;
      words >> name;
      std::string value;
      std::getline(words, value);
      const size_t v0 = value.find_first_not_of(" \t");
      if (name.empty() || v0 == std::string::npos)
        return fail(after, "expected 'slider NAME VALUE', found the end of the line");
      a.args = {name, value.substr(v0, value.find_last_not_of(" \t\r") + 1 - v0)};
    } else {
      std::string w;
      while (words >> w) a.args.push_back(w);
      if (static_cast<int>(a.args.size()) != verb->args) {
        return fail(after, "expected " + std::to_string(verb->args) + " argument" +
                               (verb->args == 1 ? "" : "s") + " after '" + a.verb + "', found " +
                               std::to_string(a.args.size()));
      }
    }
    actions.push_back(a);
  }
  return true;
}

}  // namespace liftplan
