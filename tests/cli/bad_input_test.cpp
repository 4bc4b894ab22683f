// The bad-input corpus (tests/cli/data/bad-input/index.json, written by make_corpus.py):
// every case runs the freerun binary on one defect and must exit 2 with a message naming
// the file and the key (or the option) and write nothing. Cases marked "needs":
// "strict-reader" are skipped unless FREERUN_BAD_INPUT_ALL=1 (they need the strict reader
// of issue 27 item 1).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/support/run_cli.hpp"

namespace {

namespace fs = std::filesystem;

struct BadInput {
  std::string id, needs;
  std::vector<std::string> args, expect, absent;
};

void PrintTo(const BadInput& b, std::ostream* os) { *os << b.id; }

std::vector<BadInput> corpus() {
  std::ifstream in(std::string(FREERUN_SOURCE_DIR) + "/tests/cli/data/bad-input/index.json");
  const auto j = nlohmann::json::parse(in);
  std::vector<BadInput> out;
  for (const auto& c : j.at("cases")) {
    BadInput b;
    b.id = c.at("id").get<std::string>();
    b.needs = c.value("needs", std::string());
    b.args = c.at("args").get<std::vector<std::string>>();
    b.expect = c.at("expect").get<std::vector<std::string>>();
    b.absent = c.value("absent", std::vector<std::string>());
    out.push_back(b);
  }
  return out;
}

std::string substitute(std::string s, const std::string& tmp) {
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"{out}", tmp + "/out"}, {"{tmp}", tmp}})
    for (std::size_t p; (p = s.find(key)) != std::string::npos;) s.replace(p, key.size(), value);
  return s;
}

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, ExitsTwoNamesFileAndKeyWritesNothing) {
  const BadInput& b = GetParam();
  const char* all = std::getenv("FREERUN_BAD_INPUT_ALL");
  if (!b.needs.empty() && !(all && std::string(all) == "1"))
    GTEST_SKIP() << b.id << " needs " << b.needs << " (FREERUN_BAD_INPUT_ALL=1 runs it)";
  const fs::path tmp = fs::temp_directory_path() /
                       ("freerun-bad-input-" + std::to_string(::getpid()) + "-" +
                        std::to_string(std::hash<std::string>{}(b.id)));
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  std::ofstream(tmp / "a-file") << "a regular file\n";
  std::string args;
  for (const auto& a : b.args) args += " " + quoted(substitute(a, tmp.string()));
  ASSERT_EQ(fs::current_path(), fs::path(FREERUN_SOURCE_DIR));
  const auto r = freerun::test_support::run_cli(args);
  EXPECT_EQ(r.status, 2) << b.id << ": freerun" << args << "\n" << r.output;
  for (const auto& e : b.expect)
    EXPECT_NE(r.output.find(substitute(e, tmp.string())), std::string::npos)
        << b.id << ": the message lacks \"" << e << "\":\n" << r.output;
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(tmp))
    if (e.path().filename() != "a-file") left.push_back(e.path().filename().string());
  EXPECT_TRUE(left.empty()) << b.id << ": written " << (left.empty() ? "" : left.front()) << "\n" << r.output;
  for (const auto& a : b.absent) EXPECT_FALSE(fs::exists(a)) << b.id << ": written " << a;
  fs::remove_all(tmp);
}

std::string case_name(const ::testing::TestParamInfo<BadInput>& info) {
  std::string n = info.param.id;
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInputTest, ::testing::ValuesIn(corpus()), case_name);

}  // namespace
