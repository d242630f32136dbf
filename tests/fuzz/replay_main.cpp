// A fuzz harness without libFuzzer: every file named on the command line (or in a folder named
// there) is given to LLVMFuzzerTestOneInput once. The main build runs each harness so over its
// corpus and the inputs of the bugs it found (regressions/<name>/), built by the project's own
// compiler: the findings stay fixed in every test run, without clang. `-dict=FILE` reads the
// harness's dictionary as libFuzzer does and gives each entry as an input too: an entry libFuzzer
// would refuse (it then refuses to run at all) fails the replay, naming the line.
#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

// One dictionary line as libFuzzer's ParseOneDictionaryEntry reads it: an optional name, then a
// quoted string of printable characters where the only escapes are \\, \" and \xAB.
std::optional<std::string> DictionaryEntry(const std::string& line) {
  std::size_t l = 0, r = line.size() - 1;
  while (l < r && std::isspace(static_cast<unsigned char>(line[l]))) ++l;
  while (r > l && std::isspace(static_cast<unsigned char>(line[r]))) --r;
  if (r - l < 2 || line[r] != '"') return std::nullopt;
  --r;
  while (l < r && line[l] != '"') ++l;
  if (l >= r) return std::nullopt;
  std::string entry;
  for (std::size_t i = l + 1; i <= r; ++i) {
    const unsigned char c = static_cast<unsigned char>(line[i]);
    if (!std::isprint(c) && !std::isspace(c)) return std::nullopt;
    if (c != '\\') {
      entry += static_cast<char>(c);
    } else if (i + 1 <= r && (line[i + 1] == '\\' || line[i + 1] == '"')) {
      entry += line[++i];
    } else if (i + 3 <= r && line[i + 1] == 'x' && std::isxdigit(static_cast<unsigned char>(line[i + 2])) &&
               std::isxdigit(static_cast<unsigned char>(line[i + 3]))) {
      entry += static_cast<char>(std::stoi(line.substr(i + 2, 2), nullptr, 16));
      i += 3;
    } else {
      return std::nullopt;
    }
  }
  return entry;
}

// The entries of a dictionary file; an error names the first line libFuzzer would refuse.
std::vector<std::string> Dictionary(const std::filesystem::path& path) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error("cannot read " + path.string());
  std::vector<std::string> entries;
  std::string line;
  for (int number = 1; std::getline(file, line); ++number) {
    const std::size_t first = line.find_first_not_of(" \t\r\v\f");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::optional<std::string> entry = DictionaryEntry(line);
    if (!entry) throw std::runtime_error(path.string() + ":" + std::to_string(number) + ": libFuzzer cannot read this entry: " + line);
    entries.push_back(*entry);
  }
  return entries;
}

std::vector<std::filesystem::path> Inputs(int argc, char** argv) {
  std::vector<std::filesystem::path> inputs;
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]).starts_with("-dict=")) continue;
    const std::filesystem::path path(argv[i]);
    if (!std::filesystem::is_directory(path)) {
      inputs.push_back(path);
      continue;
    }
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(path))
      if (entry.is_regular_file()) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    inputs.insert(inputs.end(), files.begin(), files.end());
  }
  return inputs;
}

}  // namespace

int Replay(const std::string& bytes) {
  return LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

int main(int argc, char** argv) {
  std::size_t entries = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (!arg.starts_with("-dict=")) continue;
    try {
      for (const std::string& entry : Dictionary(arg.substr(6))) {
        Replay(entry);
        ++entries;
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return 1;
    }
  }
  const std::vector<std::filesystem::path> inputs = Inputs(argc, argv);
  for (const std::filesystem::path& path : inputs) {
    std::ifstream file(path, std::ios::binary);
    if (!file) {
      std::fprintf(stderr, "cannot read %s\n", path.c_str());
      return 1;
    }
    const std::vector<char> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    std::fprintf(stderr, "%s\n", path.c_str());  // the input a crash or an abort() came from
    Replay(std::string(bytes.begin(), bytes.end()));
  }
  std::printf("%zu inputs, %zu dictionary entries\n", inputs.size(), entries);
  return inputs.empty() ? 1 : 0;
}
