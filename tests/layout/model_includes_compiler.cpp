// Compiled with the model stage's include folders only: the compiler is a later stage, so this
// must not compile (tests/layout/expect_include_failure.cmake).
#include "tandem/embed/compiler.hpp"
