#include "og/core/type_name.h"

#include <cxxabi.h>

#include <cstdlib>
#include <memory>

namespace og {

std::string TypeName(const std::type_info& type) {
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> name(abi::__cxa_demangle(type.name(), nullptr, nullptr, &status), std::free);
  return status == 0 && name ? name.get() : type.name();
}

std::string ClassName(const std::type_info& type) {
  std::string name = TypeName(type);
  if (name.rfind("og::", 0) == 0) name.erase(0, 4);
  return name;
}

}  // namespace og
