// Tests of block declarations: a parameter declared once is read, defaulted and checked from
// that one declaration, with errors located at the value; mistakes in a block's use of its own
// declaration are reported as bugs of the block.

#include <gtest/gtest.h>

#include <map>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "tandem/compact_location.hpp"
#include "tandem/embed/loader.hpp"
#include "tandem/registry.hpp"

namespace {

using tandem::Block;
using tandem::BlockDeclaration;
using tandem::BlockRegistry;
using tandem::Context;
using tandem::DiagramError;
using tandem::Parameters;
using tandem::SourceLocation;

/// A block with one parameter of each kind, all bound to members.
class Probe final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("probe").summary("a test block with one parameter of each kind");
    d.input("u", 2, "input, N").no_feedthrough();
    d.output("y", "n", "output");
    d.parameter("gain", &Probe::gain_).unit("N/m").positive().doc("stiffness");
    d.parameter("count", &Probe::count_).default_value(3).in(1, 10).doc("how many");
    d.parameter("enabled", &Probe::enabled_).default_value(true).doc("on or off");
    d.parameter("mode", &Probe::mode_).default_value("linear").one_of({"linear", "hold"});
    d.parameter("weights", &Probe::weights_).default_value(std::vector<double>{0.5, 1.5}).size(2);
    d.parameter("rate", &Probe::rate_).default_value(0.2).at_least(0.0).less_than(1.0);
    d.matrix("shape").optional("identity").doc("a matrix read only when given");
  }

  explicit Probe(const Parameters& p) {
    p.configure(*this);
    set_output_width(0, count_);
  }

  void output(const Context&) const override {}

  double gain_ = 0.0;
  int count_ = 0;
  bool enabled_ = false;
  std::string mode_;
  Eigen::VectorXd weights_;
  double rate_ = 0.0;
};

class Forgetful final : public Block {
 public:
  static void declare(BlockDeclaration& d) { d.type("forgetful").summary("never configured"); }
  explicit Forgetful(const Parameters&) {}
  void output(const Context&) const override {}
};

class Undeclared final : public Block {
 public:
  static void declare(BlockDeclaration& d) { d.type("undeclared").summary("reads 'anti_windup'"); }
  explicit Undeclared(const Parameters& p) {
    p.configure(*this);
    (void)p.boolean("anti_windup");
  }
  void output(const Context&) const override {}
};

BlockRegistry& registry() {
  static BlockRegistry registry;
  static const bool registered = tandem::register_block<Probe>(registry) &&
                                 tandem::register_block<Forgetful>(registry) &&
                                 tandem::register_block<Undeclared>(registry);
  (void)registered;
  return registry;
}

std::unique_ptr<Block> build(const std::string& type, const std::string& yaml) {
  std::map<std::string, tandem::SourceLocation> locations;
  const tandem::Value values = tandem::load_value_text(yaml, "test");
  int column = 1;
  for (const auto& entry : values.entries())
    locations[entry.key.text()] = {"probe.yaml", 4, column++};
  return registry().find(type)->build(Parameters("p", values, locations, {"probe.yaml", 3, 3}));
}

std::string error_of(const std::string& yaml) {
  try {
    build("probe", yaml);
  } catch (const DiagramError& e) {
    return e.what();
  }
  return "";
}

TEST(ParameterDeclaration, BoundMembersTakeGivenValuesAndDeclaredDefaults) {
  const auto block = build("probe", "{gain: 2.5}");
  const auto& probe = static_cast<const Probe&>(*block);
  EXPECT_EQ(probe.gain_, 2.5);
  EXPECT_EQ(probe.count_, 3);
  EXPECT_TRUE(probe.enabled_);
  EXPECT_EQ(probe.mode_, "linear");
  EXPECT_EQ(probe.weights_, Eigen::Vector2d(0.5, 1.5));
  EXPECT_EQ(probe.rate_, 0.2);
  // Ports come from the declaration; the family width from the constructor.
  ASSERT_EQ(block->inputs().size(), 1u);
  EXPECT_EQ(block->inputs()[0].width, 2);
  EXPECT_FALSE(block->inputs()[0].direct_feedthrough);
  EXPECT_EQ(block->outputs()[0].width, 3);

  const auto given = build("probe", "{gain: 1, count: 7, enabled: false, mode: hold}");
  EXPECT_EQ(static_cast<const Probe&>(*given).count_, 7);
  EXPECT_EQ(given->outputs()[0].width, 7);
  EXPECT_FALSE(static_cast<const Probe&>(*given).enabled_);
}

TEST(ParameterDeclaration, EachConstraintIsCheckedWithALocatedMessage) {
  EXPECT_EQ(error_of("{}"),
            "probe.yaml:3:3: error: block 'p' is missing required parameter 'gain'");
  EXPECT_EQ(error_of("{gain: -1}"),
            "probe.yaml:4:1: error: block 'p', parameter 'gain': must be > 0 (N/m), got -1");
  EXPECT_EQ(error_of("{gain: 1, count: 11}"),
            "probe.yaml:4:2: error: block 'p', parameter 'count': must be in [1, 10], got 11");
  EXPECT_EQ(error_of("{gain: 1, count: 2.5}"),
            "probe.yaml:4:2: error: block 'p', parameter 'count': expected an integer, got 2.5");
  EXPECT_EQ(error_of("{gain: 1, mode: cubic}"),
            "probe.yaml:4:2: error: block 'p', parameter 'mode': must be one of linear, hold, "
            "got 'cubic'");
  EXPECT_EQ(error_of("{gain: 1, weights: [1, 2, 3]}"),
            "probe.yaml:4:2: error: block 'p', parameter 'weights': must have 2 elements, got 3");
  EXPECT_EQ(error_of("{gain: 1, rate: 1}"),
            "probe.yaml:4:2: error: block 'p', parameter 'rate': must be in [0, 1), got 1");
  EXPECT_EQ(error_of("{gain: .nan}"),
            "probe.yaml:4:1: error: block 'p', parameter 'gain': expected a finite number, got "
            "'.nan'");
  EXPECT_EQ(error_of("{gain: 1, enabled: maybe}"),
            "probe.yaml:4:2: error: block 'p', parameter 'enabled': expected true or false");
  EXPECT_EQ(error_of("{gain: 1, shape: [[1, 2], [3]]}"),
            "probe.yaml:4:2: error: block 'p', parameter 'shape': row 1 does not have 2 elements "
            "like row 0");
  EXPECT_EQ(error_of("{gain: 1, gian: 2}"),
            "probe.yaml:4:2: error: block 'p' (probe) has no parameter 'gian' (did you mean "
            "'gain'?)");
  EXPECT_EQ(error_of("{gain: 1, period: 0}"),
            "probe.yaml:4:2: error: block 'p', parameter 'period': must be > 0 (s), got 0");
}

TEST(ParameterDeclaration, EachValueKeepsWhereItWasWrittenAndOneNotGivenIsAtTheBlock) {
  // Locations are kept compactly (a file name once per process): each value's own file and
  // place, a --set's too, come back whole.
  const std::string file = "/home/someone/studies/figure8/diagrams/probe_with_a_long_name.yaml";
  const Parameters::Values values{{"gain", tandem::Value(-1.0)}, {"count", tandem::Value(4)}};
  const std::vector<SourceLocation> where{{file, 7, 9}, {"--set", 0, 3}};
  const Parameters p("p", values, where, {file, 6, 3});
  EXPECT_EQ(p.location("gain").str(), file + ":7:9");
  // Line 0 (a --set has no line) is kept as it is, not taken for "not given".
  EXPECT_EQ(p.location("count").file, "--set");
  EXPECT_EQ(p.location("count").line, 0);
  EXPECT_EQ(p.location("count").column, 3);
  EXPECT_EQ(p.location("rate").str(), file + ":6:3");  // not given: at the block
  EXPECT_EQ(p.block_location().str(), file + ":6:3");
  try {
    p.fail("count", "too many");
    ADD_FAILURE() << "fail() returned";
  } catch (const DiagramError& e) {
    EXPECT_STREQ(e.what(), "--set: error: block 'p', parameter 'count': too many");
  }
  try {
    (void)p.declared_by(registry().find("probe")->declaration);
    ADD_FAILURE() << "gain -1 was accepted";
  } catch (const DiagramError& e) {
    EXPECT_EQ(std::string(e.what()),
              file + ":7:9: error: block 'p', parameter 'gain': must be > 0 (N/m), got -1");
  }
  // From a map of locations: a value it does not place is at the block.
  const Parameters q("q", values,
                     std::map<std::string, SourceLocation>{{"count", {"o.yaml", 2, 4}}},
                     {"q.yaml", 1, 1});
  EXPECT_EQ(q.location("gain").str(), "q.yaml:1:1");
  EXPECT_EQ(q.location("count").str(), "o.yaml:2:4");
}

TEST(ParameterDeclaration, ACompactLocationStoresItsFileNameOnceWhicheverThreadMadeIt) {
  const std::string file = "/home/someone/studies/figure8/diagrams/probe_with_a_long_name.yaml";
  const tandem::CompactLocation here(SourceLocation{file, 3, 4});
  EXPECT_EQ(here.expanded().str(), file + ":3:4");
  EXPECT_EQ(tandem::CompactLocation().expanded().str(), SourceLocation{}.str());
  EXPECT_EQ(tandem::CompactLocation(SourceLocation{"", 2, 1}).expanded().str(),
            (SourceLocation{"", 2, 1}.str()));
  std::vector<const std::string*> seen(8, nullptr);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < seen.size(); ++t)
    threads.emplace_back([&, t] {
      // Other names in between, so that the thread's cache of the last name does not answer.
      for (int i = 0; i < 100; ++i) {
        (void)tandem::CompactLocation(SourceLocation{"other" + std::to_string(i % 7), 1, 1});
        seen[t] = &tandem::CompactLocation(SourceLocation{file, i, 1}).file();
      }
    });
  for (auto& thread : threads) thread.join();
  for (const std::string* name : seen) EXPECT_EQ(name, &here.file());
}

TEST(ParameterDeclaration, TheDeclarationDocumentsItself) {
  const BlockDeclaration& d = registry().find("probe")->declaration;
  const auto* gain = d.find("gain");
  ASSERT_NE(gain, nullptr);
  EXPECT_TRUE(gain->required());
  EXPECT_EQ(gain->constraint_text(), "> 0");
  EXPECT_EQ(d.find("rate")->constraint_text(), "in [0, 1)");
  EXPECT_EQ(d.find("weights")->default_text(), "[0.5, 1.5]");
  EXPECT_EQ(d.find("mode")->constraint_text(), "one of linear, hold");
  EXPECT_FALSE(d.find("shape")->required());
  EXPECT_EQ(d.find("shape")->default_text(), "identity");
  EXPECT_EQ(d.parameter_names().front(), "period");
}

TEST(ParameterDeclaration, MisusesOfTheDeclarationAreBugsOfTheBlock) {
  try {
    registry().find("forgetful")->build(Parameters());
    FAIL() << "a constructor without p.configure(*this) was accepted";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(),
                 "the constructor of block type 'forgetful' does not call p.configure(*this)");
  }
  try {
    registry().find("undeclared")->build(Parameters());
    FAIL() << "reading an undeclared parameter was accepted";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(),
                 "block type 'undeclared' reads parameter 'anti_windup', which its declare() "
                 "does not declare");
  }
  BlockDeclaration twice;
  twice.type("twice");
  twice.number("k");
  EXPECT_THROW(twice.number("k"), std::logic_error);
  EXPECT_THROW(twice.number("period"), std::logic_error);
}

}  // namespace
