// Every bad input of tests/bad_inputs.toml, run through the built `trike`
// binary as a user runs it: exit status 2, a message on stderr that contains
// each expected piece (file, line:column, key, what was expected, the limit),
// and nothing written where --out points. tools/bad_inputs.py runs the same
// list to write the table of messages in tests/README.md.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <toml++/toml.h>
#include <vector>

#include "test_util.hpp"
namespace {

namespace fs = std::filesystem;

const std::string kTrike = TRIKE_EXECUTABLE;
const fs::path kSource = TRIKE_SOURCE_DIR;

struct BadInput {
  std::string kind, input;
  std::vector<std::string> args, expect;
  std::string out = "out";
  std::vector<std::pair<std::string, std::string>> files;
  std::vector<std::pair<std::string, std::string>> symlinks;  // name -> target
  struct Repeat {
    std::string file, head, body;
    long long times = 0;
  };
  std::optional<Repeat> repeat;
};

std::vector<std::string> strings(const toml::table& t, const char* key) {
  std::vector<std::string> out;
  if (const toml::array* a = t[key].as_array())
    for (const auto& e : *a) out.push_back(e.value_or(std::string()));
  return out;
}

toml::table load_list() { return toml::parse_file((kSource / "tests" / "bad_inputs.toml").string()); }

std::vector<BadInput> load_cases() {
  const toml::table root = load_list();
  std::vector<BadInput> cases;
  for (const auto& node : *root["case"].as_array()) {
    const toml::table& t = *node.as_table();
    BadInput c;
    c.kind = t["kind"].value_or(std::string());
    c.input = t["input"].value_or(std::string());
    c.args = strings(t, "args");
    c.expect = strings(t, "expect");
    c.out = t["out"].value_or(std::string("out"));
    if (const toml::table* f = t["files"].as_table())
      for (const auto& [name, text] : *f) c.files.emplace_back(std::string(name.str()), text.value_or(std::string()));
    if (const toml::table* l = t["symlinks"].as_table())
      for (const auto& [name, target] : *l)
        c.symlinks.emplace_back(std::string(name.str()), target.value_or(std::string()));
    if (const toml::table* r = t["repeat"].as_table())
      c.repeat = BadInput::Repeat{(*r)["file"].value_or(std::string()), (*r)["head"].value_or(std::string()),
                                  (*r)["body"].value_or(std::string()), (*r)["times"].value_or(0LL)};
    cases.push_back(c);
  }
  return cases;
}

using trike::test::read_text;

std::string quoted(const std::string& s) { return trike::test::shell_quoted(s); }

class BadInputTest : public ::testing::TestWithParam<std::size_t> {
 protected:
  static const std::vector<BadInput>& cases() {
    static const std::vector<BadInput> all = load_cases();
    return all;
  }
};

TEST(BadInputList, HasAtLeastFortyCasesCoveringEveryKind) {
  const std::vector<BadInput> all = load_cases();
  EXPECT_GE(all.size(), 40u);
  for (const char* kind : {"scene", "sweep", "command", "cli"})
    EXPECT_GE(std::count_if(all.begin(), all.end(), [&](const BadInput& c) { return c.kind == kind; }), 5) << kind;
}

TEST_P(BadInputTest, ExitsTwoWithALocatedMessageAndWritesNothing) {
  const BadInput& c = cases().at(GetParam());
  SCOPED_TRACE(c.kind + ": " + c.input);
  const fs::path dir = fs::temp_directory_path() / ("trike_bad_input_" + std::to_string(GetParam()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  static const toml::table list = load_list();
  std::ofstream(dir / "good.toml") << list["good_scene"].value_or(std::string());
  std::ofstream(dir / "good.csv") << list["good_commands"].value_or(std::string());
  for (const auto& [name, text] : c.files) {
    fs::create_directories((dir / name).parent_path());
    std::ofstream(dir / name, std::ios::binary) << text;
  }
  for (const auto& [name, target] : c.symlinks) fs::create_symlink(target, dir / name);
  if (c.repeat) {
    std::ofstream f(dir / c.repeat->file, std::ios::binary);
    f << c.repeat->head;
    for (long long i = 0; i < c.repeat->times; ++i) f << c.repeat->body;
  }

  std::string command = "cd " + quoted(dir.string()) + " && " + quoted(kTrike);
  for (const auto& a : c.args) command += " " + quoted(a);
  const trike::test::CommandResult r = trike::test::run_command(command, dir);
  const int status = r.status;
  const std::string& err = r.err;

  EXPECT_EQ(status, 2) << err;
  for (const auto& piece : c.expect) EXPECT_NE(err.find(piece), std::string::npos) << "missing '" << piece << "' in\n" << err;
  std::error_code ec;  // an `out` through a symlink loop cannot exist
  EXPECT_FALSE(fs::exists(dir / c.out, ec)) << c.out << " was written";
  EXPECT_EQ(r.out, "") << "bad input printed a result";
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(AllCases, BadInputTest, ::testing::Range<std::size_t>(0, load_cases().size()),
                         [](const ::testing::TestParamInfo<std::size_t>& info) {
                           // "scene_07": stable across runs, and the trace names the input.
                           static const std::vector<BadInput> all = load_cases();
                           std::string n = all.at(info.param).kind + "_";
                           if (info.param < 10) n += "0";
                           return n + std::to_string(info.param);
                         });

}  // namespace
