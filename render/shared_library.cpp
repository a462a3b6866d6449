#include "render/shared_library.h"

#include <dlfcn.h>

namespace crawlerlab::render {

SharedLibrary::SharedLibrary(std::initializer_list<const char*> names) {
  std::string tried, reason;
  for (const char* n : names) {
    // Lazy binding, as at process start: binding every function of LLVM at once cost a video
    // about 0.05 s.
    handle_ = ::dlopen(n, RTLD_LAZY | RTLD_LOCAL);
    if (handle_) {
      name_ = n;
      return;
    }
    tried += (tried.empty() ? "" : ", ") + std::string(n);
    const char* err = ::dlerror();
    // The first name's reason: the later ones are fallbacks, and their "not found" says less.
    if (reason.empty()) reason = err ? err : "unknown reason";
  }
  throw std::runtime_error("cannot load " + tried + ": " + reason);
}

void* SharedLibrary::address(const char* symbol) const {
  ::dlerror();
  void* p = ::dlsym(handle_, symbol);
  if (!p) throw std::runtime_error(name_ + " has no function " + symbol);
  return p;
}

}  // namespace crawlerlab::render
