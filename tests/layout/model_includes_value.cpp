// Compiled with the model stage's include folders only: the value tree is the model's own
// header, so this compiles (the control of model_includes_compiler.cpp).
#include "tandem/value.hpp"

int main() { return tandem::Value(2.0).number() == 2.0 ? 0 : 1; }
