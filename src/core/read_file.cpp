#include "og/core/read_file.h"

#include <fstream>
#include <sstream>

#include "og/core/error.h"

namespace og {

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read " + path);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

}  // namespace og
