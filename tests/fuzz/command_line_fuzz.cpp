// The command line: arguments separated by zero bytes (or newlines) through the whole parser —
// the commands, --size, --keys, --frame(s), --format, --renderer, --timeout, --memory, the names
// for og new — which must answer with a valid parse or one line of plain words, never more.
#include <string>
#include <vector>

#include "og/app/command_line.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args(1);
  for (std::size_t i = 0; i < size && args.size() <= 64; ++i) {
    const char c = static_cast<char>(data[i]);
    if (c == '\0' || c == '\n') {
      args.emplace_back();
    } else {
      args.back() += c;
    }
  }
  const std::string message = og::CheckCommandLine(args);
  if (message.find('\n') != std::string::npos) std::abort();  // one line
  return 0;
}
