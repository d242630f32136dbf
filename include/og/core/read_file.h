/// ReadFile: the whole contents of a file, as bytes.
#pragma once
#include <string>

namespace og {

// Throws og::Error "cannot read PATH" when the file cannot be opened.
std::string ReadFile(const std::string& path);

}  // namespace og
