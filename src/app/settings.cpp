#include "og/app/settings.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>

#include "og/app/output_format.h"
#include "og/app/render_job.h"
#include "og/core/error.h"

namespace og {

namespace fs = std::filesystem;

namespace {

std::string Trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) return {};
  return text.substr(first, text.find_last_not_of(" \t\r") - first + 1);
}

bool ParseBool(const std::string& value) {
  static const std::map<std::string, bool> words{{"true", true},  {"yes", true}, {"on", true},  {"1", true},
                                                 {"false", false}, {"no", false}, {"off", false}, {"0", false}};
  const auto word = words.find(value);
  if (word == words.end()) throw Error("write true or false, not '" + value + "'");
  return word->second;
}

void CheckPosition(const std::string& value) {
  if (value != "auto" && !std::regex_match(value, std::regex(R"(-?\d{1,5}\s*,\s*-?\d{1,5})")))
    throw Error("write X,Y (e.g. 100,50) or auto, not '" + value + "'");
}

// Each key: how its value is checked and stored, and how it is shown.
struct Key {
  std::string name;
  std::function<void(Settings&, const std::string&)> store;
  std::function<std::string(const Settings&)> show;
};

const std::vector<Key>& Keys() {
  static const std::vector<Key> keys{
      {"output_folder",
       [](Settings& s, const std::string& v) {
         if (v.empty()) throw Error("the folder must not be empty");
         s.output_folder = v;
       },
       [](const Settings& s) { return s.output_folder; }},
      {"picture_size", [](Settings& s, const std::string& v) {
         ParseImageSize(v);
         s.picture_size = v;
       },
       [](const Settings& s) { return s.picture_size; }},
      {"window_size", [](Settings& s, const std::string& v) {
         ParseImageSize(v);
         s.window_size = v;
       },
       [](const Settings& s) { return s.window_size; }},
      {"window_position", [](Settings& s, const std::string& v) {
         CheckPosition(v);
         s.window_position = v;
       },
       [](const Settings& s) { return s.window_position; }},
      {"allow_restart", [](Settings& s, const std::string& v) { s.allow_restart = ParseBool(v); },
       [](const Settings& s) { return std::string(s.allow_restart ? "true" : "false"); }},
      {"renderer", [](Settings& s, const std::string& v) {
         ParsePixelRenderer(v);
         s.renderer = v;
       },
       [](const Settings& s) { return s.renderer; }},
  };
  return keys;
}

// The settings one file makes: key → (value, "FILE:LINE").
std::map<std::string, std::pair<std::string, std::string>> ReadFile(const std::string& file) {
  std::map<std::string, std::pair<std::string, std::string>> found;
  std::ifstream in(file);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string where = file + ":" + std::to_string(number);
    const std::string text = Trim(line.substr(0, line.find_first_of("#;")));
    if (text.empty() || (text.front() == '[' && text.back() == ']')) continue;
    const auto equals = text.find('=');
    if (equals == std::string::npos) throw Error(where + ": '" + text + "' is not key = value");
    const std::string key = Trim(text.substr(0, equals)), value = Trim(text.substr(equals + 1));
    const auto& keys = Keys();
    if (std::none_of(keys.begin(), keys.end(), [&](const Key& k) { return k.name == key; })) {
      std::string known;
      for (const Key& k : keys) known += (known.empty() ? "" : ", ") + k.name;
      throw Error(where + ": unknown key '" + key + "' (known: " + known + ")");
    }
    if (found.count(key)) throw Error(where + ": key '" + key + "' is set twice (first at " + found[key].second + ")");
    found[key] = {value, where};
  }
  return found;
}

}  // namespace

Settings Settings::Read(const std::vector<std::string>& files) {
  std::vector<std::map<std::string, std::pair<std::string, std::string>>> read;
  for (const std::string& file : files) {
    std::error_code ec;
    if (fs::is_regular_file(file, ec)) read.push_back(ReadFile(file));
  }
  Settings settings;
  for (const Key& key : Keys()) {
    std::string source = "default";
    for (const auto& file : read) {
      const auto found = file.find(key.name);
      if (found == file.end()) continue;
      const auto& [value, where] = found->second;
      try {
        key.store(settings, value);
      } catch (const Error& e) {
        throw Error(where + ": key '" + key.name + "': " + e.what());
      }
      source = where;
      break;
    }
    settings.entries.push_back({key.name, key.show(settings), source});
  }
  return settings;
}

std::vector<std::string> Settings::Files() {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  const char* home = std::getenv("HOME");
  std::vector<std::string> files{"og.ini"};
  if (xdg && *xdg)
    files.push_back((fs::path(xdg) / "opengeom" / "og.ini").string());
  else if (home && *home)
    files.push_back((fs::path(home) / ".config" / "opengeom" / "og.ini").string());
  return files;
}

const Settings& Settings::Current() {
  static const Settings current = Read(Files());
  return current;
}

}  // namespace og
