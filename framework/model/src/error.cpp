#include "tandem/error.hpp"

#include <algorithm>
#include <tuple>

namespace tandem {

std::string SourceLocation::str() const {
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    s += ":" + std::to_string(line);
    if (column > 0) s += ":" + std::to_string(column);
  }
  return s;
}

DiagramError::DiagramError(SourceLocation where, const std::string& message)
    : std::runtime_error(where.str() + ": error: " + message),
      where_(std::move(where)),
      message_(message) {}

std::string DiagramError::joined(std::vector<DiagramError>& errors) {
  std::vector<DiagramError> flat;
  for (const auto& error : errors)
    for (auto& one : error.errors()) flat.push_back(std::move(one));
  std::stable_sort(flat.begin(), flat.end(), [](const DiagramError& a, const DiagramError& b) {
    return std::tie(a.where_.file, a.where_.line, a.where_.column) <
           std::tie(b.where_.file, b.where_.line, b.where_.column);
  });
  // The same error twice is said once; so is the same mistake inside a subsystem met again in
  // its second instance (same place in the inner file, another instance's block name).
  flat.erase(std::unique(flat.begin(), flat.end(),
                         [](const DiagramError& a, const DiagramError& b) {
                           if (std::string(a.what()) == b.what()) return true;
                           const char* instance = " (in subsystem '";
                           return a.where_.line > 0 && a.where_.file == b.where_.file &&
                                  a.where_.line == b.where_.line &&
                                  a.where_.column == b.where_.column &&
                                  a.message_.find(instance) != std::string::npos &&
                                  b.message_.find(instance) != std::string::npos;
                         }),
             flat.end());
  errors = std::move(flat);
  std::string text;
  for (const auto& error : errors) text += (text.empty() ? "" : "\n") + std::string(error.what());
  return text;
}

DiagramError::DiagramError(std::vector<DiagramError> errors)
    : std::runtime_error(joined(errors)),
      where_(errors.front().where_),
      message_(errors.front().message_) {
  for (std::size_t i = 1; i < errors.size(); ++i)
    others_.emplace_back(errors[i].where_, errors[i].message_);
}

std::vector<DiagramError> DiagramError::errors() const {
  std::vector<DiagramError> all{DiagramError(where_, message_)};
  for (const auto& [where, message] : others_) all.emplace_back(where, message);
  return all;
}

}  // namespace tandem
