// Tests of the editor support: the diagram schema (`tandem schema`) and the Markdown block
// reference (`tandem blocks --markdown`). tests/schema/validate_diagrams.py validates the
// diagrams against the schema; tests/schema/check_blocks_doc.py keeps docs/blocks.md current.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <set>
#include <string>

#include "tandem/block_catalog.hpp"
#include "tandem/diagram_schema.hpp"
#include "tandem/json.hpp"

namespace {

using tandem::BlockRegistry;
using tandem::parameter_default_value;
using tandem::ParameterDoc;

const BlockRegistry& registry() { return BlockRegistry::instance(); }

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(Schema, BuiltInParametersHaveTypesTheSchemaKnows) {
  const std::set<std::string> known = {"number", "integer", "boolean",
                                       "string", "vector",  "matrix"};
  ASSERT_FALSE(registry().entries().empty());
  for (const auto& [type, entry] : registry().entries())
    for (const auto& parameter : entry.info.parameters)
      EXPECT_TRUE(known.count(parameter.type))
          << type << "." << parameter.name << " has type '" << parameter.type
          << "'; the schema and docs know number, integer, boolean, string, vector, matrix";
}

TEST(Schema, HasARulePerBlockTypeAndSubsystems) {
  const std::string schema = tandem::diagram_schema_json(registry());
  EXPECT_EQ(schema.rfind("{\n  \"$schema\": \"https://json-schema.org/draft/2020-12/schema\"", 0),
            0u);
  for (const auto& [type, entry] : registry().entries()) {
    EXPECT_TRUE(contains(schema, "\"const\": \"" + type + "\"")) << type;
    EXPECT_TRUE(contains(schema, tandem::json_quote(entry.info.summary))) << type;
  }
  EXPECT_TRUE(contains(schema, "\"const\": \"subsystem\""));
  EXPECT_EQ(schema, tandem::diagram_schema_json(registry()));  // deterministic
}

TEST(Schema, MarkdownHasAHeadingAndIndexEntryPerType) {
  const std::string markdown = tandem::block_catalog_markdown(registry());
  EXPECT_EQ(markdown.rfind("# Block reference\n", 0), 0u);
  for (const auto& [type, entry] : registry().entries()) {
    EXPECT_TRUE(contains(markdown, "\n## `" + type + "`\n\n" + entry.info.summary + "\n")) << type;
    EXPECT_TRUE(contains(markdown, "| [`" + type + "`](#" + type + ") |")) << type;
  }
  // A required parameter's row.
  const std::string gain = markdown.substr(markdown.find("\n## `gain`"));
  EXPECT_TRUE(contains(gain, "| `k` | matrix | *required* | ")) << gain.substr(0, 600);
}

TEST(Schema, DefaultValuesAreValuesOfTheirTypeOrNothing) {
  auto value = [](const std::string& type, const std::string& text) {
    return parameter_default_value(ParameterDoc{"p", type, text, ""});
  };
  EXPECT_FALSE(value("number", ""));  // required
  EXPECT_EQ(value("number", "1.5")->as<double>(), 1.5);
  EXPECT_FALSE(value("number", "[1, 2]"));
  EXPECT_EQ(value("integer", "20")->as<int>(), 20);
  EXPECT_FALSE(value("integer", "size of x0"));
  EXPECT_FALSE(value("integer", "2.5"));
  EXPECT_EQ(value("vector", "[2e3, 1e6]")->size(), 2u);
  EXPECT_TRUE(value("vector", "0")->IsScalar());
  EXPECT_FALSE(value("vector", "[[1, 2]]"));
  EXPECT_EQ(value("matrix", "[[1, 2], [3, 4]]")->size(), 2u);
  EXPECT_FALSE(value("matrix", "[[1, 2], [3]]"));
  EXPECT_FALSE(value("matrix", "zeros"));
  EXPECT_EQ(value("string", "++")->Scalar(), "++");
  EXPECT_TRUE(value("boolean", "false"));
  EXPECT_FALSE(value("boolean", "maybe"));
}

int exit_code(const std::string& arguments) {
  const std::string command = std::string(TANDEM_BINARY) + " " + arguments + " >/dev/null 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(Schema, CommandLinePrintsSchemaAndMarkdown) {
  EXPECT_EQ(exit_code("schema"), 0);
  EXPECT_EQ(exit_code("blocks --markdown"), 0);
  EXPECT_EQ(exit_code("blocks --markdown --json"), 2);  // one format at a time
  EXPECT_EQ(exit_code("schema extra"), 2);
}

}  // namespace
