#pragma once
/// A system library that only some runs need (libmatio for a MAT log, libzip for an FMU, the
/// live scope's HTTP server), loaded with dlopen the first time one of its functions is
/// asked for instead of at the program's start: each library linked at start costs every run
/// its loading and relocation, a few milliseconds for HDF5's and OpenSSL's trees alone.

#include <mutex>
#include <string>

namespace tandem {

/// One optional library, opened on first use (thread-safe) and kept open until the process
/// ends (its functions may be called from destructors at exit).
class OptionalLibrary {
 public:
  /// `file` is what dlopen is given (a soname such as "libmatio.so.11", or a path); `purpose`
  /// says what needs it, for the message when it cannot be loaded ("a MAT-file log").
  OptionalLibrary(std::string file, std::string purpose);
  OptionalLibrary(const OptionalLibrary&) = delete;
  OptionalLibrary& operator=(const OptionalLibrary&) = delete;

  /// The address of `name`, loading the library first if needed. Throws RuntimeFailure
  /// naming the library, the purpose and dlerror()'s reason if the library or the symbol
  /// cannot be found.
  void* symbol(const char* name);

  /// `name` as a pointer of the type of `Function` (a function's declaration from the
  /// library's own header: `function<decltype(&Mat_Close)>("Mat_Close")`).
  template <class Function>
  Function function(const char* name) {
    return reinterpret_cast<Function>(symbol(name));
  }

  /// Whether the library is already loaded (by this object).
  bool loaded() const;

 private:
  void open();

  std::string file_;
  std::string purpose_;
  mutable std::mutex mutex_;
  void* handle_ = nullptr;
};

}  // namespace tandem
