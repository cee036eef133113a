#include "tandem/embed/optional_library.hpp"

#include <dlfcn.h>

#include "tandem/error.hpp"

namespace tandem {

OptionalLibrary::OptionalLibrary(std::string file, std::string purpose)
    : file_(std::move(file)), purpose_(std::move(purpose)) {}

void OptionalLibrary::open() {
  dlerror();
  // RTLD_LOCAL: its symbols serve this object's lookups only, as if it were private.
  handle_ = dlopen(file_.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle_ == nullptr) {
    const char* reason = dlerror();
    throw RuntimeFailure("cannot load " + file_ + ", which " + purpose_ +
                         " needs: " + (reason ? reason : "unknown dlopen error"));
  }
}

void* OptionalLibrary::symbol(const char* name) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (handle_ == nullptr) open();
  dlerror();
  void* address = dlsym(handle_, name);
  if (address == nullptr) {
    const char* reason = dlerror();
    throw RuntimeFailure("no function " + std::string(name) + " in " + file_ + " (" + purpose_ +
                         "): " + (reason ? reason : "not found"));
  }
  return address;
}

bool OptionalLibrary::loaded() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return handle_ != nullptr;
}

}  // namespace tandem
