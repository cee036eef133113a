#include "formula_error.hpp"

#include <algorithm>

namespace tandem::passes {

DiagramError formula_error(const Value& written, const SourceLocation& where,
                           const std::vector<std::size_t>& origins, const FormulaFailure& failure,
                           const std::string& what) {
  const std::string& text = written.text();
  SourceLocation at = where;
  const SourceLocation own = written.location();
  // A formula given in a file (not by a --set, which has no lines) is located at itself, and
  // pointed into where muParser says where the error is.
  if (own.line > 0 && own.file == where.file) {
    at = own;
    std::size_t offset = failure.position;
    if (offset != std::string::npos && !origins.empty())
      offset = offset < origins.size() ? origins[offset] : text.size();
    // Columns count characters; a formula on several lines (a folded scalar) is shown at its
    // start, since where its lines break is not known here.
    if (offset != std::string::npos && text.find('\n') == std::string::npos) {
      offset = std::min(offset, text.size());
      int characters = 0;
      for (std::size_t i = 0; i < offset; ++i)
        if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) ++characters;
      at.column += characters + (written.quoted() ? 1 : 0);
    }
  }
  return DiagramError(at, what + ": " + failure.message(text));
}

}  // namespace tandem::passes
