#pragma once
// RAII holders of the SUNDIALS objects both solvers need.

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include "tandem/error.hpp"

namespace tandem {

/// A SUNDIALS context and a serial vector wrapping caller-owned storage.
class SundialsVector {
 public:
  SundialsVector(double* data, int size) {
    if (SUNContext_Create(nullptr, &context_) != 0)
      throw RuntimeFailure("cannot create a SUNDIALS context");
    vector_ = N_VMake_Serial(size, data, context_);
    if (vector_ == nullptr) throw RuntimeFailure("cannot create a SUNDIALS vector");
  }
  ~SundialsVector() {
    N_VDestroy(vector_);
    SUNContext_Free(&context_);
  }
  SundialsVector(const SundialsVector&) = delete;
  SundialsVector& operator=(const SundialsVector&) = delete;

  SUNContext context() const { return context_; }
  N_Vector vector() const { return vector_; }

 private:
  SUNContext context_ = nullptr;
  N_Vector vector_ = nullptr;
};

}  // namespace tandem
