// The limits of Cad3Data's model files, checked before assimp reads a byte of the data: the
// formats it accepts, the largest file, and header counts that the file's bytes must be able to
// hold (an OFF, PLY or binary STL header can claim a billion vertices in thirty bytes, and
// assimp allocates what the header claims).
#pragma once
#include <cstdint>
#include <string>

namespace og::cad3_limits {

inline constexpr std::uint64_t kMaxFileBytes = std::uint64_t(1) << 30;  // 1 GiB
inline constexpr std::uint64_t kMaxElements = 10'000'000;               // vertices, faces, … of one kind
inline constexpr std::size_t kMaxHeaderBytes = 64 * 1024;               // a PLY header

// The model formats read: "obj", "stl", "ply" or "off" from the file's extension (any case);
// throws og::Error naming `who` and the file for any other.
std::string ModelFormat(const std::string& who, const std::string& file);

// Throws og::Error naming `who` and the file when `head` (the first kMaxHeaderBytes of the file,
// or all of it) with the file's `size` breaks a limit: too large a file, more elements than
// kMaxElements, or more than the rest of the file can hold; a PLY header with a line that is not
// one of its keywords; in an ASCII PLY file (read whole from `file`), a value that is not a number
// or a list count that is not a whole number up to 1000.
void CheckCounts(const std::string& who, const std::string& file, const std::string& format, const std::string& head,
                 std::uint64_t size);

}  // namespace og::cad3_limits
