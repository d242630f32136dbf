// RunPovray: renders a .pov file to a PNG file with the povray program (Debian povray 3.7), found
// on PATH. Throws og::Error in one line: povray missing, or its own first error message.
#pragma once
#include <string>

namespace og::povray {

// The povray program on PATH, or "" when there is none.
std::string FindPovray();

// `png` must end in ".png" (povray adds the extension otherwise). Antialiased adaptively (+AM2,
// threshold 0.1, depth 3: thin lines keep their coverage), no display window.
void RunPovray(const std::string& pov, const std::string& png, int width, int height);

}  // namespace og::povray
