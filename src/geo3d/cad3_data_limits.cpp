#include "cad3_data_limits.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "og/core/error.h"

namespace og::cad3_limits {

namespace {

[[noreturn]] void Refuse(const std::string& who, const std::string& file, const std::string& why) {
  throw Error(who + ": '" + file + "' " + why);
}

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

// A count as the header writes it: digits only, read without overflow (anything above the
// limits is refused anyway, so the value saturates).
bool ReadCount(const std::string& text, std::size_t& at, std::uint64_t& value) {
  if (at >= text.size() || !std::isdigit(static_cast<unsigned char>(text[at]))) return false;
  value = 0;
  for (; at < text.size() && std::isdigit(static_cast<unsigned char>(text[at])); ++at)
    value = std::min<std::uint64_t>(value * 10 + static_cast<std::uint64_t>(text[at] - '0'), kMaxElements * 1000);
  return true;
}

// Whitespace and '#' comments, as the OFF reader skips them between tokens.
void SkipOffSpace(const std::string& text, std::size_t& at) {
  for (;;) {
    while (at < text.size() && IsSpace(text[at])) ++at;
    if (at >= text.size() || text[at] != '#') return;
    while (at < text.size() && text[at] != '\n') ++at;
  }
}

void CheckElements(const std::string& who, const std::string& file, const std::string& what, std::uint64_t count,
                   std::uint64_t bytes_each, std::uint64_t bytes_left) {
  if (count > kMaxElements)
    Refuse(who, file, "claims " + std::to_string(count) + " " + what + ", more than the " + std::to_string(kMaxElements) +
                          " a model may have");
  if (bytes_each > 0 && count > (bytes_left + 1) / bytes_each)
    Refuse(who, file, "claims " + std::to_string(count) + " " + what + " but its remaining " + std::to_string(bytes_left) +
                          " bytes hold at most " + std::to_string((bytes_left + 1) / bytes_each) +
                          ": the file lies about its counts");
}

// OFF, read the way the reader does: optional letters S T, C, N, 4, n, the keyword OFF, the
// dimension after an 'n', then the vertex and face counts. A vertex takes at least two bytes a
// coordinate, a face two ("0" and a line end: the reader skips it but allocates for it).
void CheckOff(const std::string& who, const std::string& file, const std::string& head, std::uint64_t size) {
  const std::size_t n = head.size();
  const auto is = [&](std::size_t at, const char* text) { return head.compare(at, std::char_traits<char>::length(text), text) == 0; };
  std::size_t at = 0;
  SkipOffSpace(head, at);
  if (at + 2 < n && is(at, "ST")) at += 2;
  for (const char letter : {'C', 'N', '4'})
    if (at + 1 < n && head[at] == letter) ++at;
  const bool has_dimension = at + 1 < n && head[at] == 'n';
  if (has_dimension) ++at;
  if (at + 3 < n && is(at, "OFF")) at += 3;
  SkipOffSpace(head, at);
  std::uint64_t dimensions = 3;
  if (has_dimension) {
    ReadCount(head, at, dimensions);
    if (dimensions > 3) return;  // the reader refuses more than three coordinates itself
  }
  std::uint64_t vertices = 0, faces = 0;
  SkipOffSpace(head, at);
  ReadCount(head, at, vertices);
  SkipOffSpace(head, at);
  ReadCount(head, at, faces);
  const std::uint64_t left = size > at ? size - at : 0;
  CheckElements(who, file, "vertices", vertices, 2 * std::max<std::uint64_t>(dimensions, 1), left);
  CheckElements(who, file, "faces", faces, 2, left);
}

// The bytes of one of PLY's scalar types in a binary file; 0 for a name that is not one of them.
std::uint64_t PlyTypeBytes(const std::string& type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" || type == "float32") return 4;
  if (type == "double" || type == "float64") return 8;
  return 0;
}

// One binary value of a PLY scalar type (known to PlyTypeBytes) at `at`, as a double.
double PlyBinaryValue(const unsigned char* at, const std::string& type, bool big_endian) {
  const std::uint64_t n = PlyTypeBytes(type);
  unsigned char bytes[8];
  for (std::uint64_t i = 0; i < n; ++i) bytes[i] = at[big_endian ? n - 1 - i : i];
  const auto as = [&](auto value) {
    std::memcpy(&value, bytes, sizeof value);
    return static_cast<double>(value);
  };
  if (type == "char" || type == "int8") return as(std::int8_t{});
  if (type == "uchar" || type == "uint8") return as(std::uint8_t{});
  if (type == "short" || type == "int16") return as(std::int16_t{});
  if (type == "ushort" || type == "uint16") return as(std::uint16_t{});
  if (type == "int" || type == "int32") return as(std::int32_t{});
  if (type == "uint" || type == "uint32") return as(std::uint32_t{});
  if (type == "float" || type == "float32") return as(float{});
  return as(double{});
}

// A PLY element as its header line and property lines declare it.
struct PlyElement {
  std::string name;
  std::uint64_t count = 0, bytes = 0;
  std::vector<bool> lists;          // a property a list (a count, then that many values), else one value
  std::vector<std::string> names;   // the properties' names
  std::vector<std::string> types;   // a scalar's type, or a list's count type
  std::vector<std::string> values;  // a list's value type (empty for a scalar)
};

// The PLY header's lines up to the one that is just "end_header" (the offset after it in `end`).
// Every line must start with one of the header's keywords: assimp's reader loops for ever on a
// header whose last line only contains "end_header" (e.g. "end_hend_header").
std::vector<std::string> PlyHeaderLines(const std::string& who, const std::string& file, const std::string& head,
                                        std::size_t& end) {
  std::vector<std::string> lines;
  std::size_t at = 0;
  while (at < head.size()) {
    std::size_t stop = head.find('\n', at);
    if (stop == std::string::npos) break;
    std::string line = head.substr(at, stop - at);
    at = stop + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string keyword, rest;
    words >> keyword >> rest;
    if (keyword == "end_header" && rest.empty()) {
      end = at;
      return lines;
    }
    const bool known = keyword == "ply" || keyword == "format" || keyword == "comment" || keyword == "obj_info" ||
                       keyword == "element" || keyword == "property";
    if (!known || (keyword == "ply") != lines.empty())
      Refuse(who, file, "has a PLY header line that is not one of ply, format, comment, obj_info, element, property "
                        "or end_header: '" + line.substr(0, 80) + "'");
    lines.push_back(line);
  }
  Refuse(who, file, "has no PLY end_header within its first " + std::to_string(kMaxHeaderBytes / 1024) + " KB");
}

// PLY: every element's count times the fewest bytes one of it takes (a byte and a separator a
// value in ASCII, the sizes of its scalars and list counts in binary) must fit after the header.
void CheckPly(const std::string& who, const std::string& file, const std::string& head, std::uint64_t size,
              std::vector<PlyElement>& elements, std::size_t& end, std::string& kind) {
  kind = "ascii";
  for (const std::string& line : PlyHeaderLines(who, file, head, end)) {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "format") {
      words >> kind;
    } else if (keyword == "element") {
      PlyElement e;
      std::string count;
      words >> e.name >> count;
      std::size_t at = 0;
      if (!ReadCount(count, at, e.count) || at != count.size())
        Refuse(who, file, "has a PLY element line without a count: '" + line.substr(0, 80) + "'");
      elements.push_back(e);
    } else if (keyword == "property" && !elements.empty()) {
      std::string type, count_type;
      words >> type;
      std::string value_type, name;
      if (type == "list") words >> count_type >> value_type;
      words >> name;
      for (const std::string& t : type == "list" ? std::vector{count_type, value_type} : std::vector{type})
        if (PlyTypeBytes(t) == 0)
          Refuse(who, file, "has a PLY property of a type that is not one of PLY's (char, uchar, short, ushort, int, "
                            "uint, float, double and their sized names): '" + line.substr(0, 80) + "'");
      PlyElement& e = elements.back();
      e.bytes += kind == "ascii" ? 2 : PlyTypeBytes(type == "list" ? count_type : type);
      e.lists.push_back(type == "list");
      e.names.push_back(name);
      e.types.push_back(type == "list" ? count_type : type);
      e.values.push_back(value_type);
    }
  }
  std::uint64_t left = size > end ? size - end : 0;
  for (const PlyElement& e : elements) {
    CheckElements(who, file, e.name + " elements", e.count, e.bytes, left);
    left -= std::min(left, e.count * e.bytes);
  }
}

bool IsNumber(const std::string& token) {
  char* stop = nullptr;
  std::strtod(token.c_str(), &stop);
  return !token.empty() && stop == token.c_str() + token.size();
}

std::uint64_t PlyVertexCount(const std::vector<PlyElement>& elements) {
  for (const PlyElement& e : elements)
    if (e.name == "vertex") return e.count;
  return 0;
}

// The list of a face's vertex indices, the one list whose values assimp uses as indices.
bool IsFaceIndices(const PlyElement& e, std::size_t p) {
  return e.name == "face" && (e.names[p] == "vertex_indices" || e.names[p] == "vertex_index");
}

// ASCII PLY, as assimp's reader takes it: each element a line of the values its header declares,
// each a number, each list count a whole number up to 1000, each of a face's vertex indices one of
// the vertices (the reader crashes later on a word among a face's indices, or on a face whose
// line holds more or fewer values than its count).
void CheckPlyValues(const std::string& who, const std::string& file, const std::vector<PlyElement>& elements,
                    std::size_t end) {
  std::ifstream in(file, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(end));
  const std::uint64_t vertices = PlyVertexCount(elements);
  std::string line, token;
  for (const PlyElement& e : elements)
    for (std::uint64_t row = 0; row < e.count; ++row) {
      const std::string where = e.name + " element " + std::to_string(row + 1);
      if (!std::getline(in, line))
        Refuse(who, file, "ends in " + where + " of the " + std::to_string(e.count) + " its PLY header declares");
      std::istringstream values(line);
      const auto next = [&]() {
        if (!(values >> token))
          Refuse(who, file, "has fewer values in PLY " + where + " than its header declares: '" + line.substr(0, 40) + "'");
        if (!IsNumber(token))
          Refuse(who, file, "has a PLY value that is not a number in " + where + ": '" + token.substr(0, 40) + "'");
      };
      for (std::size_t p = 0; p < e.lists.size(); ++p) {
        next();
        if (!e.lists[p]) continue;
        std::size_t at = 0;
        std::uint64_t n = 0;
        if (!ReadCount(token, at, n) || at != token.size() || n > 1000)
          Refuse(who, file, "has a PLY list count that is not a whole number up to 1000 in " + where + ": '" +
                                token.substr(0, 40) + "'");
        const bool indices = IsFaceIndices(e, p);
        for (std::uint64_t i = 0; i < n; ++i) {
          next();
          std::uint64_t index = 0;
          at = 0;
          if (indices && (!ReadCount(token, at, index) || at != token.size() || index >= vertices))
            Refuse(who, file, "has a vertex index in PLY " + where + " that is not one of its " +
                                  std::to_string(vertices) + " vertices: '" + token.substr(0, 40) + "'");
        }
      }
      if (values >> token)
        Refuse(who, file, "has more values in PLY " + where + " than its header declares: '" + line.substr(0, 40) + "'");
    }
}

// Binary PLY, walked as assimp's reader walks it: an element without lists takes its fixed bytes,
// an element with lists is read row by row, each list count a whole number up to 1000 and each of
// a face's vertex indices one of the vertices; the file must hold every element it declares.
void CheckPlyBinary(const std::string& who, const std::string& file, const std::vector<PlyElement>& elements,
                    std::size_t end, std::uint64_t size, bool big_endian) {
  std::ifstream in(file, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(end));
  const std::uint64_t vertices = PlyVertexCount(elements);
  std::uint64_t at = end;
  std::vector<unsigned char> bytes;
  // Where a refusal is, made only for the message: a name for every row would cost more than the walk.
  const auto where = [](const PlyElement& e, std::uint64_t row) { return "PLY " + e.name + " element " + std::to_string(row + 1); };
  const auto skip = [&](std::uint64_t n, const PlyElement& e, std::uint64_t row) {
    if (n > size - std::min(size, at))
      Refuse(who, file, "ends in " + where(e, row) + " of the binary data its PLY header declares");
    at += n;
  };
  const auto read = [&](std::uint64_t n, const PlyElement& e, std::uint64_t row) {
    skip(n, e, row);
    bytes.resize(n);
    in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(n));
  };
  for (const PlyElement& e : elements) {
    if (std::find(e.lists.begin(), e.lists.end(), true) == e.lists.end()) {
      skip(e.count * e.bytes, e, e.count - 1);  // CheckPly has bounded the product
      in.seekg(static_cast<std::streamoff>(at));
      continue;
    }
    for (std::uint64_t row = 0; row < e.count; ++row)
      for (std::size_t p = 0; p < e.lists.size(); ++p) {
        read(PlyTypeBytes(e.types[p]), e, row);
        if (!e.lists[p]) continue;
        const double n = PlyBinaryValue(bytes.data(), e.types[p], big_endian);
        if (!(n >= 0 && n <= 1000 && n == std::floor(n)))
          Refuse(who, file, "has a list count that is not a whole number up to 1000 in " + where(e, row));
        const std::uint64_t each = PlyTypeBytes(e.values[p]);
        read(static_cast<std::uint64_t>(n) * each, e, row);
        for (std::uint64_t i = 0; IsFaceIndices(e, p) && i < static_cast<std::uint64_t>(n); ++i) {
          const double index = PlyBinaryValue(bytes.data() + i * each, e.values[p], big_endian);
          if (!(index >= 0 && index < static_cast<double>(vertices) && index == std::floor(index)))
            Refuse(who, file, "has a vertex index in " + where(e, row) + " that is not one of its " +
                                  std::to_string(vertices) + " vertices");
        }
      }
  }
}

// Binary STL: 80 bytes of text, a 32-bit triangle count, 50 bytes a triangle. The reader takes a
// file for binary when 84 + 50 · count equals its size in 32-bit arithmetic, which a count
// near 2^32 / 50 satisfies for a small file.
void CheckStl(const std::string& who, const std::string& file, const std::string& head, std::uint64_t size) {
  if (size < 84 || head.size() < 84) return;
  const auto byte = [&](int i) { return static_cast<std::uint64_t>(static_cast<unsigned char>(head[80 + i])); };
  const std::uint64_t count = byte(0) | byte(1) << 8 | byte(2) << 16 | byte(3) << 24;
  const std::uint64_t wanted = 84 + 50 * count;
  if (static_cast<std::uint32_t>(wanted) == static_cast<std::uint32_t>(size) && wanted != size)
    Refuse(who, file, "claims " + std::to_string(count) + " triangles in " + std::to_string(size) +
                          " bytes: the file lies about its counts");
  if (wanted == size) CheckElements(who, file, "triangles", count, 50, size - 84);
}

}  // namespace

std::string ModelFormat(const std::string& who, const std::string& file) {
  const std::size_t dot = file.rfind('.');
  const std::size_t slash = file.rfind('/');
  const std::string format = dot == std::string::npos || (slash != std::string::npos && dot < slash) ? "" : Lower(file.substr(dot + 1));
  if (format != "obj" && format != "stl" && format != "ply" && format != "off")
    Refuse(who, file, "is not a model file that opengeom reads (.obj, .stl, .ply or .off)");
  return format;
}

void CheckCounts(const std::string& who, const std::string& file, const std::string& format, const std::string& head,
                 std::uint64_t size) {
  if (size > kMaxFileBytes)
    Refuse(who, file, "has " + std::to_string(size) + " bytes, more than the " + std::to_string(kMaxFileBytes >> 20) +
                          " MB a model file may have");
  if (format == "off") CheckOff(who, file, head, size);
  if (format == "ply") {
    std::vector<PlyElement> elements;
    std::size_t end = 0;
    std::string kind;
    CheckPly(who, file, head, size, elements, end, kind);
    if (kind == "ascii")
      CheckPlyValues(who, file, elements, end);
    else if (kind == "binary_little_endian" || kind == "binary_big_endian")
      CheckPlyBinary(who, file, elements, end, size, kind == "binary_big_endian");
    else
      Refuse(who, file, "has a PLY format that is not ascii, binary_little_endian or binary_big_endian: '" +
                            kind.substr(0, 40) + "'");
  }
  if (format == "stl") CheckStl(who, file, head, size);
}

}  // namespace og::cad3_limits
