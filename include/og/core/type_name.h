#pragma once
// The readable names of C++ types, for error messages that name the object they speak of.
#include <string>
#include <typeinfo>

namespace og {

// The demangled name: "og::RegPrism", "int", "(anonymous namespace)::MyScene".
std::string TypeName(const std::type_info& type);

// The same without the library's namespace: "RegPrism", "Polyhedron", a user's class.
std::string ClassName(const std::type_info& type);

}  // namespace og
