// Tests of the editor support: the diagram schema (`tandem schema`) and the Markdown block
// reference (`tandem blocks --markdown`). tests/schema/validate_diagrams.py validates the
// diagrams against the schema; tests/schema/check_blocks_doc.py keeps docs/blocks.md current.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "tandem/embed/block_catalog.hpp"
#include "tandem/embed/diagram_schema.hpp"

namespace {

using tandem::BlockRegistry;

const BlockRegistry& registry() { return BlockRegistry::instance(); }

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(Schema, EveryDeclaredDefaultIsAnAllowedValueOfItsParameter) {
  ASSERT_FALSE(registry().entries().empty());
  for (const auto& [type, entry] : registry().entries())
    for (const auto& parameter : entry.declaration.parameters()) {
      if (!parameter.default_node()) continue;
      EXPECT_EQ(parameter.check(*parameter.default_node()), "")
          << type << "." << parameter.name() << " default " << parameter.default_text();
    }
}

TEST(Schema, HasARulePerBlockTypeAndSubsystems) {
  const std::string schema = tandem::diagram_schema_json(registry());
  EXPECT_EQ(schema.rfind("{\n  \"$schema\": \"https://json-schema.org/draft/2020-12/schema\"", 0),
            0u);
  for (const auto& [type, entry] : registry().entries()) {
    EXPECT_TRUE(contains(schema, "\"const\": \"" + type + "\"")) << type;
    EXPECT_TRUE(contains(schema, nlohmann::json(entry.declaration.summary_text()).dump())) << type;
  }
  EXPECT_TRUE(contains(schema, "\"const\": \"subsystem\""));
  EXPECT_EQ(schema, tandem::diagram_schema_json(registry()));  // deterministic
}

TEST(Schema, MarkdownHasAHeadingAndIndexEntryPerType) {
  const std::string markdown = tandem::block_catalog_markdown(registry());
  EXPECT_EQ(markdown.rfind("# Block reference\n", 0), 0u);
  for (const auto& [type, entry] : registry().entries()) {
    EXPECT_TRUE(
        contains(markdown, "\n## `" + type + "`\n\n" + entry.declaration.summary_text() + "\n"))
        << type;
    EXPECT_TRUE(contains(markdown, "| [`" + type + "`](#" + type + ") |")) << type;
  }
  // A required parameter's row.
  const std::string gain = markdown.substr(markdown.find("\n## `gain`"));
  EXPECT_TRUE(contains(gain, "| `k` | matrix |  |  | *required* | ")) << gain.substr(0, 600);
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
