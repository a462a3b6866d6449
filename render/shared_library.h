// A shared library opened when first needed (dlopen) instead of when the process starts.
//
// OSMesa (with LLVM) and libav (with its codecs) bring about 150 libraries that the dynamic
// linker would otherwise map and relocate before main for every command, 0.1 s, also for the
// commands that never render or encode. Each user resolves the few functions it calls into a
// struct of pointers typed by the library's own declarations (decltype), so a signature that
// does not match the headers does not compile.
#pragma once

#include <initializer_list>
#include <stdexcept>
#include <string>

namespace crawlerlab::render {

class SharedLibrary {
 public:
  // Opens the first of `names` (file names the loader searches for) that loads; throws
  // std::runtime_error naming them and the loader's reason. Never closed: functions of it may
  // be called until the process exits.
  explicit SharedLibrary(std::initializer_list<const char*> names);

  // Returns the function `symbol` as a pointer of type F; throws std::runtime_error when the
  // library has no such symbol.
  template <class F>
  F function(const char* symbol) const {
    return reinterpret_cast<F>(address(symbol));
  }

  // The file name that was opened.
  const std::string& name() const { return name_; }

 private:
  void* address(const char* symbol) const;
  void* handle_ = nullptr;
  std::string name_;
};

// In an Api struct: the member `name`, the function `name` of its SharedLibrary member `lib`,
// typed by the library's own declaration of it.
#define CRAWLERLAB_LIBRARY_FUNCTION(lib, name) decltype(&::name) name = lib.function<decltype(&::name)>(#name);

// Returns the one Api (a struct of SharedLibrary members and the functions resolved from them),
// built on its first use; when that fails it throws Error with `what` and the reason, and the
// next call tries again.
template <class Api, class Error = std::runtime_error>
const Api& loaded_api(const char* what) {
  try {
    static const Api api;
    return api;
  } catch (const std::runtime_error& e) {
    throw Error(std::string(what) + ": " + e.what());
  }
}

}  // namespace crawlerlab::render
