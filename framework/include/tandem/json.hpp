#pragma once
/// Minimal JSON text helpers for the command line's machine-readable output.

#include <string>

namespace tandem {

/// `text` as a quoted JSON string.
std::string json_quote(const std::string& text);
/// A number as JSON (non-finite values become null).
std::string json_number(double value);

}  // namespace tandem
